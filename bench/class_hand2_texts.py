"""A second class of hand-written submissions for bench/class_hand.py (`--texts class_hand2_texts`).

The same format as bench/class_hand_texts.py (TEMPLATES, RENAMES; see its docstring), written in other ways and
with other mistakes: `#ifdef` / `#if` branches left in, a `while` / `do … while` loop over a local array of one
light, `out` parameters for two results, a vec2 of two results, structs returned by value into fields, a struct
constructor, vec4 swizzle arithmetic, `sqrt(dot(x, x))` and `distance()` lengths, a `switch`, ternary chains,
a reflection written out by hand (a projection helper), a mat3 of the vectors, globals written in main, a value
computed twice, nested helper calls, overloaded helpers, function-like macros, a loop over the colour's channels,
Spanish / Italian / Dutch / Portuguese / Swedish / Polish / Finnish / Japanese / Turkish names,
bool arithmetic for a choice, an array of the three terms summed in a loop. The mistakes are ones the
first class does not make: out arguments or a struct's fields swapped, the wrong exponent variable, the light
colour squared, the specular colour missing, `dot(x, x)` taken for the length, the w of a direction set to 1,
the cut-off tested against the angle, smoothstep for the linear roll-off, a normal map's channels in the wrong
order or one component's sign flipped, a max whose result is thrown away, a mode `#define` left on the wrong
branch, …
"""

from __future__ import annotations

from class_hand_texts import BLINN_UNIFORMS, BUMP_UNIFORMS, DIFFUSE_UNIFORMS, SPOT_UNIFORMS

#: the second submission of a template: its inputs, uniforms and output under another student's names
RENAMES = {
    "blinn_phong": {"u_light_position": "uLightPos", "u_light_color": "uLightCol", "u_eye_position": "uCamera",
                    "u_ambient": "uAmbient", "u_diffuse_color": "uKd", "u_specular_color": "uKs",
                    "u_shininess": "uNs", "v_normal": "fs_normal", "v_position": "fs_pos",
                    "frag_color": "outColor"},
    "diffuse": {"u_light_direction": "sunDir", "u_light_diffuse": "sunColor", "u_material_diffuse": "baseColor",
                "v_normal": "n_world", "frag_color": "o_color"},
    "spot_light": {"u_light_position": "spotPos", "u_spot_target": "spotAim", "u_spot_arc": "cosCone",
                   "u_smooth": "useSoftEdge", "u_light_color": "spotColor", "u_ambient": "ambientCol",
                   "u_diffuse_color": "materialKd", "v_position": "P_ws", "v_normal": "N_ws",
                   "frag_color": "out_frag"},
    "bump_map": {"v_uv": "uv0", "v_light_dir": "lightTS", "v_eye_dir": "viewTS", "v_color": "vertColor",
                 "u_normal_map": "bumpTex", "u_specular_color": "specTint", "u_shininess": "gloss",
                 "frag_color": "finalColor"},
}
RENAMES["phong"] = RENAMES["blinn_phong"]

#: the inputs and uniforms of class_hand_texts' templates without their `out` line (written in each text here)
LIT_INPUTS, SPOT_INPUTS, BUMP_INPUTS, DIFFUSE_INPUTS = (
    block.replace("\nout vec4 frag_color;\n", "") for block in (BLINN_UNIFORMS, SPOT_UNIFORMS, BUMP_UNIFORMS,
                                                              DIFFUSE_UNIFORMS))

TEMPLATES: list[dict] = []

# ------------------------------------------------------------------------------------------------------ blinn_phong

TEMPLATES.append(dict(
    family="blinn_phong",
    styles=["ifdef_branches", "out_params_pair", "global_written_in_main", "names:kd_ks"],
    text="""
#version 330 core
#define BLINN
""" + LIT_INPUTS + """
out vec4 frag_color;

vec3 gN;   // set in main, read by the helper

// the two factors of one light: kd for the diffuse part, ks for the highlight
void terms(vec3 lp, vec3 ep, vec3 p, out float kd, out float ks)
{
    vec3 ld = normalize(lp - p);
    vec3 vd = normalize(ep - p);
    kd = max(dot(gN, ld), 0.0);
#ifdef BLINN
    vec3 hv = normalize(ld + vd);
    ks = pow(max(dot(gN, hv), 0.0), u_shininess);
#else
    vec3 rv = reflect(-ld, gN);
    ks = pow(max(dot(rv, vd), 0.0), u_shininess);
#endif
    if (kd <= 0.0) ks = 0.0;
}

void main()
{
    gN = normalize(v_normal);
    float kd, ks;
    terms(u_light_position, u_eye_position, v_position, kd, ks);
    vec3 amb = u_ambient * u_diffuse_color;
    vec3 dif = kd * u_light_color * u_diffuse_color;
    vec3 spe = ks * u_light_color * u_specular_color;
    frag_color = vec4(amb + dif + spe, 1.0);
}
""",
    bugs=[
        dict(kind="out_args_swapped", old="terms(u_light_position, u_eye_position, v_position, kd, ks);",
             new="terms(u_light_position, u_eye_position, v_position, ks, kd);", steps=["diffuse", "specular"],
             note="the diffuse factor lands in ks and the highlight in kd"),
        dict(kind="wrong_exponent_variable", old="ks = pow(max(dot(gN, hv), 0.0), u_shininess);",
             new="ks = pow(max(dot(gN, hv), 0.0), kd);", steps=["spec_power"], variant=1),
        dict(kind="light_colour_squared", old="vec3 dif = kd * u_light_color * u_diffuse_color;",
             new="vec3 dif = kd * u_light_color * u_light_color * u_diffuse_color;", steps=["diffuse"]),
    ],
))

TEMPLATES.append(dict(
    family="blinn_phong",
    styles=["names:spanish", "while_over_array", "struct_return_into_fields", "define_count", "layout_location"],
    text="""
#version 330 core
// Practica 3: Blinn-Phong con un arreglo de luces (por ahora una)
#define NUM_LUCES 1
""" + LIT_INPUTS + """
layout(location = 0) out vec4 frag_color;

struct Aporte {
    vec3 difusa;
    vec3 especular;
};

Aporte luz(vec3 n, vec3 pos, vec3 col, vec3 p, vec3 ojo)
{
    Aporte a;
    vec3 l = normalize(pos - p);
    vec3 v = normalize(ojo - p);
    vec3 h = normalize(l + v);
    float lambert = max(dot(n, l), 0.0);
    float brillo = lambert > 0.0 ? pow(max(dot(n, h), 0.0), u_shininess) : 0.0;
    a.difusa = lambert * col * u_diffuse_color;
    a.especular = brillo * col * u_specular_color;
    return a;
}

void main()
{
    vec3 posiciones[NUM_LUCES] = vec3[NUM_LUCES](u_light_position);
    vec3 colores[NUM_LUCES] = vec3[NUM_LUCES](u_light_color);
    vec3 normal = normalize(v_normal);
    vec3 total = u_ambient * u_diffuse_color;
    int i = 0;
    while (i < NUM_LUCES) {
        Aporte a = luz(normal, posiciones[i], colores[i], v_position, u_eye_position);
        total += a.difusa;
        total += a.especular;
        i++;
    }
    frag_color = vec4(total, 1.0);
}
""",
    bugs=[
        dict(kind="specular_colour_missing", old="a.especular = brillo * col * u_specular_color;",
             new="a.especular = brillo * col;", steps=["specular"]),
        dict(kind="eye_is_light", old="vec3 v = normalize(ojo - p);", new="vec3 v = normalize(pos - p);",
             steps=["view_dir"], note="the view direction from the light's position", variant=1),
        dict(kind="diffuse_added_twice", old="total += a.especular;", new="total += a.difusa;", steps=["color"],
             note="the diffuse part added a second time in the specular's place"),
    ],
))

TEMPLATES.append(dict(
    family="blinn_phong",
    styles=["names:italian", "vec4_swizzle_math", "inversesqrt_dot", "vec2_of_cosines",
            "float_of_bool"],
    text="""
#version 330 core
// Blinn-Phong, tutto in vec4
""" + LIT_INPUTS + """
out vec4 frag_color;

void main() {
    vec4 punto = vec4(v_position, 1.0);
    vec4 luce = vec4(u_light_position, 1.0);
    vec4 occhio = vec4(u_eye_position, 1.0);

    vec4 n = vec4(v_normal, 0.0);
    n *= inversesqrt(dot(n, n));
    vec4 l = luce - punto;
    l *= inversesqrt(dot(l, l));
    vec4 v = occhio - punto;
    v *= inversesqrt(dot(v.xyz, v.xyz));
    vec4 h = vec4(normalize(l.xyz + v.xyz), 0.0);

    vec2 coseni = max(vec2(dot(n.xyz, l.xyz), dot(n.xyz, h.xyz)), vec2(0.0));
    vec4 kd = vec4(u_diffuse_color, 1.0);
    vec4 ks = vec4(u_specular_color, 0.0);
    vec4 luceCol = vec4(u_light_color, 1.0);

    float s = pow(coseni.y, u_shininess) * float(coseni.x > 0.0);
    vec4 colore = vec4(u_ambient, 0.0) * kd + coseni.x * luceCol * kd + s * luceCol * ks;
    frag_color = vec4(colore.rgb, 1.0);
}
""",
    bugs=[
        dict(kind="length_squared_normalize", old="l *= inversesqrt(dot(l, l));",
             new="l /= dot(l, l);", steps=["light_dir"], note="dot(l, l) taken for the length"),
        dict(kind="swizzle_typo", old="dot(n.xyz, h.xyz)", new="dot(n.xyz, h.xzy)", steps=["n_dot_h"],
             variant=1),
        dict(kind="guard_inverted", old="float(coseni.x > 0.0)", new="float(coseni.x < 0.0)",
             steps=["spec_power"], note="the clamped cosine is never below 0: no highlight anywhere"),
    ],
))

TEMPLATES.append(dict(
    family="blinn_phong",
    styles=["names:dutch", "nested_helper_calls", "declarations_at_top", "value_computed_twice",
            "assign_sum_step_by_step"],
    text="""
#version 330 core
""" + LIT_INPUTS + """
out vec4 frag_color;

float positief(float x) { return max(x, 0.0); }
vec3 richting(vec3 van, vec3 naar) { return normalize(naar - van); }
vec3 halfweg(vec3 a, vec3 b) { return normalize(a + b); }
float glans(vec3 n, vec3 h, float exponent) { return pow(positief(dot(n, h)), exponent); }

void main()
{
    vec3 n; vec3 naarLicht; vec3 naarOog;
    float diffuus; float spiegel;
    vec3 kleur;

    n = normalize(v_normal);
    naarLicht = richting(v_position, u_light_position);
    naarOog = richting(v_position, u_eye_position);
    diffuus = positief(dot(normalize(v_normal), naarLicht));
    spiegel = diffuus > 0.0 ? glans(n, halfweg(naarLicht, naarOog), u_shininess) : 0.0;

    kleur = u_ambient * u_diffuse_color;
    kleur = kleur + diffuus * u_light_color * u_diffuse_color;
    kleur = kleur + spiegel * u_light_color * u_specular_color;
    frag_color = vec4(kleur, 1.0);
}
""",
    bugs=[
        dict(kind="helper_args_swapped", old="naarLicht = richting(v_position, u_light_position);",
             new="naarLicht = richting(u_light_position, v_position);", steps=["light_dir"],
             note="from the light to the point"),
        dict(kind="second_normal_not_normalized", old="positief(dot(normalize(v_normal), naarLicht))",
             new="positief(dot(v_normal, naarLicht))", steps=["n_dot_l"], variant=1,
             note="the normal normalized again for N.L, once without normalize"),
        dict(kind="accumulation_overwritten", old="kleur = kleur + spiegel * u_light_color * u_specular_color;",
             new="kleur = spiegel * u_light_color * u_specular_color;", steps=["color"]),
    ],
))

# ------------------------------------------------------------------------------------------------------------ phong

TEMPLATES.append(dict(
    family="phong",
    styles=["names:portuguese", "reflect_by_hand", "helper:projection", "one_sum_expression"],
    text="""
#version 330 core
// Phong: R = 2 (N.L) N - L, escrito a mao
""" + LIT_INPUTS + """
out vec4 frag_color;

vec3 projecao(vec3 v, vec3 n) { return dot(v, n) * n; }        // a parte de v ao longo de n
vec3 espelho(vec3 l, vec3 n) { return 2.0 * projecao(l, n) - l; } // l espelhado em torno de n

void main()
{
    vec3 n = normalize(v_normal);
    vec3 l = normalize(u_light_position - v_position);
    vec3 o = normalize(u_eye_position - v_position);
    vec3 r = espelho(l, n);
    float cd = max(dot(n, l), 0.0);
    float ce = max(dot(r, o), 0.0);
    float brilho = cd > 0.0 ? pow(ce, u_shininess) : 0.0;
    vec3 cor = u_ambient * u_diffuse_color + cd * u_light_color * u_diffuse_color
             + brilho * u_light_color * u_specular_color;
    frag_color = vec4(cor, 1.0);
}
""",
    bugs=[
        dict(kind="projection_not_doubled", old="return 2.0 * projecao(l, n) - l;", new="return projecao(l, n) - l;",
             steps=["reflect_dir"]),
        dict(kind="view_not_normalized", old="vec3 o = normalize(u_eye_position - v_position);",
             new="vec3 o = u_eye_position - v_position;", steps=["view_dir"], variant=1),
        dict(kind="missing_rv_clamp", old="float ce = max(dot(r, o), 0.0);", new="float ce = dot(r, o);",
             steps=["r_dot_v"], note="pow of a negative cosine"),
    ],
))

TEMPLATES.append(dict(
    family="phong",
    styles=["names:short", "struct_return_into_fields", "helper:mkVecs", "if_one_line", "declaration_list_split"],
    text="""
#version 330 core
""" + LIT_INPUTS + """
out vec4 frag_color;

struct Vecs { vec3 n; vec3 l; vec3 v; vec3 r; };

Vecs mkVecs(vec3 nrm, vec3 pos, vec3 lp, vec3 ep)
{
    Vecs o;
    o.n = normalize(nrm);
    o.l = normalize(lp - pos);
    o.v = normalize(ep - pos);
    o.r = reflect(-o.l, o.n);
    return o;
}

void main()
{
    Vecs w = mkVecs(v_normal, v_position, u_light_position, u_eye_position);
    float kd = max(dot(w.n, w.l), 0.0);
    float rv = max(dot(w.r, w.v), 0.0);
    float ks = 0.0;
    if (kd > 0.0) ks = pow(rv, u_shininess);
    vec3 amb = u_ambient * u_diffuse_color, dif = kd * u_light_color * u_diffuse_color,
         spc = ks * u_light_color * u_specular_color;
    frag_color = vec4(amb + dif + spc, 1.0);
}
""",
    bugs=[
        dict(kind="faceforward_to_eye", old="o.n = normalize(nrm);",
             new="o.n = faceforward(normalize(nrm), pos - ep, normalize(nrm));",
             steps=["normal"], note="the normal turned towards the eye (two-sided)"),
        dict(kind="reflect_view_not_light", old="o.r = reflect(-o.l, o.n);", new="o.r = reflect(-o.v, o.n);",
             steps=["reflect_dir"], variant=1),
        dict(kind="ambient_specular_material", old="vec3 amb = u_ambient * u_diffuse_color,",
             new="vec3 amb = u_ambient * u_specular_color,", steps=["ambient"]),
    ],
))

TEMPLATES.append(dict(
    family="phong",
    styles=["names:swedish", "do_while_over_array", "vec2_pair_return", "array_assigned"],
    text="""
#version 330 core
#define ANTAL 1
""" + LIT_INPUTS + """
out vec4 frag_color;

// x: diffus, y: spekular
vec2 faktorer(vec3 n, vec3 l, vec3 v, float exponent)
{
    float d = max(dot(n, l), 0.0);
    vec3 r = reflect(-l, n);
    float s = pow(max(dot(r, v), 0.0), exponent);
    return vec2(d, d > 0.0 ? s : 0.0);
}

void main()
{
    vec3 ljusPos[ANTAL];
    ljusPos[0] = u_light_position;
    vec3 n = normalize(v_normal);
    vec3 oga = normalize(u_eye_position - v_position);
    vec3 farg = u_ambient * u_diffuse_color;
    int k = 0;
    do {
        vec3 ljus = normalize(ljusPos[k] - v_position);
        vec2 f = faktorer(n, ljus, oga, u_shininess);
        farg += f.x * u_light_color * u_diffuse_color;
        farg += f.y * u_light_color * u_specular_color;
        k++;
    } while (k < ANTAL);
    frag_color = vec4(farg, 1.0);
}
""",
    bugs=[
        dict(kind="pair_component_swapped", old="farg += f.y * u_light_color * u_specular_color;",
             new="farg += f.x * u_light_color * u_specular_color;", steps=["specular"],
             note="the diffuse factor f.x read for the highlight"),
        dict(kind="guard_on_specular", old="return vec2(d, d > 0.0 ? s : 0.0);",
             new="return vec2(d, s > 0.0 ? s : 0.0);", steps=["spec_power"], variant=1,
             note="the highlight guarded by itself, not by N.L"),
        dict(kind="distance_attenuation", old="farg += f.x * u_light_color * u_diffuse_color;",
             new="farg += f.x * u_light_color * u_diffuse_color / length(ljusPos[k] - v_position);",
             steps=["diffuse"], note="the diffuse part divided by the light's distance, which the lab has not"),
    ],
))

TEMPLATES.append(dict(
    family="phong",
    styles=["globals_written_in_main", "mat3_of_vectors", "if_preprocessor", "ternary_chain", "ternary_for_max"],
    text="""
#version 330 core
#define USE_PHONG 1
""" + LIT_INPUTS + """
out vec4 frag_color;

vec3 N, L, V;   // filled in by main

float sat(float x) { return x < 0.0 ? 0.0 : x; }

void main()
{
    N = normalize(v_normal);
    L = normalize(u_light_position - v_position);
    V = normalize(u_eye_position - v_position);
    mat3 M = mat3(N, L, V);   // columns: normal, light, view
#if USE_PHONG
    vec3 R = reflect(-M[1], M[0]);
    float spec = dot(R, M[2]);
#else
    vec3 H = normalize(M[1] + M[2]);
    float spec = dot(M[0], H);
#endif
    float diff = sat(dot(M[0], M[1]));
    spec = diff <= 0.0 ? 0.0 : spec <= 0.0 ? 0.0 : pow(spec, u_shininess);

    vec3 ambient = u_ambient * u_diffuse_color;
    vec3 diffuse = diff * u_light_color * u_diffuse_color;
    vec3 specular = spec * u_light_color * u_specular_color;
    frag_color = vec4(ambient + diffuse + specular, 1.0);
}
""",
    bugs=[
        dict(kind="r_dot_n", old="float spec = dot(R, M[2]);", new="float spec = dot(R, M[0]);", steps=["r_dot_v"],
             note="the wrong column: R.N instead of R.V"),
        dict(kind="specular_times_lambert", old="vec3 specular = spec * u_light_color * u_specular_color;",
             new="vec3 specular = spec * diff * u_light_color * u_specular_color;", steps=["specular"], variant=1),
        dict(kind="saturate_as_step", old="float sat(float x) { return x < 0.0 ? 0.0 : x; }",
             new="float sat(float x) { return x < 0.0 ? 0.0 : 1.0; }", steps=["n_dot_l"]),
    ],
))

# ---------------------------------------------------------------------------------------------------------- diffuse

TEMPLATES.append(dict(
    family="diffuse",
    styles=["names:polish", "vec4_swizzle_math", "inversesqrt_dot", "sqrt_dot_length", "normalize_in_place"],
    text="""
#version 330 core
""" + DIFFUSE_INPUTS + """
out vec4 frag_color;

void main() {
    vec4 normalna = vec4(v_normal, 0.0);
    normalna *= inversesqrt(dot(normalna, normalna));
    vec4 swiatlo = vec4(-u_light_direction, 0.0);
    swiatlo /= sqrt(dot(swiatlo, swiatlo));
    float cosinus = max(dot(normalna, swiatlo), 0.0);
    vec4 kolor = cosinus * vec4(u_light_diffuse, 1.0) * vec4(u_material_diffuse, 1.0);
    frag_color = vec4(kolor.rgb, 1.0);
}
""",
    bugs=[
        dict(kind="direction_w_one", old="vec4 swiatlo = vec4(-u_light_direction, 0.0);",
             new="vec4 swiatlo = vec4(-u_light_direction, 1.0);", steps=["light_dir"],
             note="a direction with w = 1 is normalized with w in its length"),
        dict(kind="colours_added", old="cosinus * vec4(u_light_diffuse, 1.0) * vec4(u_material_diffuse, 1.0)",
             new="cosinus * (vec4(u_light_diffuse, 1.0) + vec4(u_material_diffuse, 1.0))", steps=["diffuse"],
             variant=1),
        dict(kind="length_squared_normalize", old="swiatlo /= sqrt(dot(swiatlo, swiatlo));",
             new="swiatlo /= dot(swiatlo, swiatlo);", steps=["light_dir"]),
    ],
))

TEMPLATES.append(dict(
    family="diffuse",
    styles=["names:abbrev", "overloaded_helper", "nested_helper_calls", "ifdef_dead_branch", "one_line_main"],
    text="""
#version 330 core
// #define GAMMA
""" + DIFFUSE_INPUTS + """
out vec4 frag_color;

vec3 toLight(vec3 travel) { return normalize(-travel); }
float lambert(vec3 n, vec3 l) { return max(dot(n, l), 0.0); }
vec3 lambert(vec3 n, vec3 l, vec3 lc, vec3 mc) { return lambert(n, l) * lc * mc; }

void main() {
    vec3 c = lambert(normalize(v_normal), toLight(u_light_direction), u_light_diffuse, u_material_diffuse);
#ifdef GAMMA
    c = pow(c, vec3(1.0 / 2.2));
#endif
    frag_color = vec4(c, 1.0);
}
""",
    bugs=[
        dict(kind="light_colour_squared", old="return lambert(n, l) * lc * mc;", new="return lambert(n, l) * lc * lc;",
             steps=["diffuse"], note="the light colour in the material's place"),
        dict(kind="negated_twice", old="toLight(u_light_direction)", new="toLight(-u_light_direction)",
             steps=["light_dir"], variant=1, note="negated in the call and again in the helper"),
        dict(kind="faceforward_to_light", old="lambert(normalize(v_normal), toLight",
             new="lambert(faceforward(normalize(v_normal), u_light_direction, normalize(v_normal)), toLight",
             steps=["normal"], note="the normal turned towards the light: two-sided lighting"),
    ],
))

TEMPLATES.append(dict(
    family="diffuse",
    styles=["names:finnish", "out_params_pair", "global_written_in_main", "declarations_at_top", "divide_by_length",
            "accumulate:*="],
    text="""
#version 330 core
""" + DIFFUSE_INPUTS + """
out vec4 frag_color;

vec3 valoSuunta;   // valon suunta, asetetaan mainissa

void valmistele(in vec3 raaka, out vec3 n, out float pituus)
{
    pituus = length(raaka);
    n = raaka / pituus;
}

void main()
{
    vec3 normaali;
    float pituus;
    float kerroin;
    vec3 vari;

    valoSuunta = normalize(-u_light_direction);
    valmistele(v_normal, normaali, pituus);

    kerroin = dot(normaali, valoSuunta);
    kerroin = max(kerroin, 0.0);

    vari = kerroin * u_light_diffuse;
    vari *= u_material_diffuse;
    frag_color = vec4(vari, 1.0);
}
""",
    bugs=[
        dict(kind="max_result_discarded", old="kerroin = max(kerroin, 0.0);", new="max(kerroin, 0.0);",
             steps=["n_dot_l"], note="the clamp's result is never assigned"),
        dict(kind="length_of_other_vector", old="pituus = length(raaka);", new="pituus = length(valoSuunta);",
             steps=["normal"], note="divided by the (unit) light direction's length"),
        dict(kind="light_colour_squared", old="vari = kerroin * u_light_diffuse;",
             new="vari = kerroin * u_light_diffuse * u_light_diffuse;", steps=["diffuse"], variant=1),
    ],
))

TEMPLATES.append(dict(
    family="diffuse",
    styles=["if_preprocessor_modes", "struct_return_into_fields", "ternary_for_max", "names:camel"],
    text="""
#version 330 core
#define MODE_LAMBERT 0
#define MODE_HALF_LAMBERT 1
#define MODE MODE_LAMBERT
""" + DIFFUSE_INPUTS + """
out vec4 frag_color;

struct Surface { vec3 n; vec3 l; float cosTheta; };

Surface surface(vec3 normal, vec3 lightTravel)
{
    Surface s;
    s.n = normalize(normal);
    s.l = normalize(-lightTravel);
    s.cosTheta = dot(s.n, s.l);
    return s;
}

void main()
{
    Surface s = surface(v_normal, u_light_direction);
    float k;
#if MODE == MODE_HALF_LAMBERT
    k = s.cosTheta * 0.5 + 0.5;
#else
    k = s.cosTheta > 0.0 ? s.cosTheta : 0.0;
#endif
    frag_color = vec4(k * u_light_diffuse * u_material_diffuse, 1.0);
}
""",
    bugs=[
        dict(kind="half_lambert_selected", old="#define MODE MODE_LAMBERT", new="#define MODE MODE_HALF_LAMBERT",
             steps=["n_dot_l"], note="the mode switch left on half-Lambert: (N.L) / 2 + 1/2"),
        dict(kind="raw_param_not_field", old="s.cosTheta = dot(s.n, s.l);", new="s.cosTheta = dot(normal, s.l);",
             steps=["n_dot_l"], variant=1, note="the raw parameter read instead of the normalized field"),
    ],
))

# ------------------------------------------------------------------------------------------------------- spot_light

TEMPLATES.append(dict(
    family="spot_light",
    styles=["names:spanish", "switch_on_mode", "helper:cono", "one_sum_expression"],
    text="""
#version 330 core
""" + SPOT_INPUTS + """
out vec4 frag_color;

float cono(vec3 eje, vec3 haciaPunto, float arco, bool suave)
{
    float c = dot(eje, haciaPunto);
    int modo = suave ? 1 : 0;
    float f = 0.0;
    switch (modo) {
    case 0:
        f = c < arco ? 0.0 : 1.0;
        break;
    default:
        f = clamp((c - arco) / (1.0 - arco), 0.0, 1.0);
        break;
    }
    return f;
}

void main()
{
    vec3 n = normalize(v_normal);
    vec3 l = normalize(u_light_position - v_position);
    float ndl = max(dot(n, l), 0.0);
    vec3 eje = normalize(u_spot_target - u_light_position);
    vec3 haciaPunto = normalize(v_position - u_light_position);
    float foco = cono(eje, haciaPunto, u_spot_arc, u_smooth);
    vec3 color = u_ambient * u_diffuse_color + foco * ndl * u_light_color * u_diffuse_color;
    frag_color = vec4(color, 1.0);
}
""",
    bugs=[
        dict(kind="cutoff_against_angle", old="f = c < arco ? 0.0 : 1.0;", new="f = acos(c) > arco ? 0.0 : 1.0;",
             steps=["spot_cutoff"], note="the angle compared with a cosine"),
        dict(kind="smoothstep_for_ramp", old="f = clamp((c - arco) / (1.0 - arco), 0.0, 1.0);",
             new="f = smoothstep(arco, 1.0, c);", steps=["spot_ramp", "spot_rolloff"], variant=1),
        dict(kind="spot_axis_not_normalized", old="vec3 eje = normalize(u_spot_target - u_light_position);",
             new="vec3 eje = u_spot_target - u_light_position;", steps=["spot_dir"]),
    ],
))

TEMPLATES.append(dict(
    family="spot_light",
    styles=["names:abbrev", "vec4_positions", "distance_length", "ternary_chain_clamp", "global_written_in_main",
            "write_rgb"],
    text="""
#version 330 core
""" + SPOT_INPUTS + """
out vec4 frag_color;

vec4 P;   // the shaded point, set in main

float rolloff(float x) { return x < 0.0 ? 0.0 : x > 1.0 ? 1.0 : x; }

void main()
{
    P = vec4(v_position, 1.0);
    vec4 LP = vec4(u_light_position, 1.0);
    vec4 TP = vec4(u_spot_target, 1.0);
    vec3 N = normalize(v_normal);
    vec3 L = (LP - P).xyz / distance(LP.xyz, P.xyz);
    float NL = max(dot(N, L), 0.0);
    vec3 axis = normalize((TP - LP).xyz);
    vec3 ray = normalize(P.xyz - LP.xyz);
    float cosA = dot(axis, ray);
    float hard = cosA < u_spot_arc ? 0.0 : 1.0;
    float soft = rolloff((cosA - u_spot_arc) / (1.0 - u_spot_arc));
    float k = u_smooth ? soft : hard;
    vec4 col = vec4(u_ambient * u_diffuse_color, 1.0);
    col.rgb += k * NL * u_light_color * u_diffuse_color;
    frag_color = col;
}
""",
    bugs=[
        dict(kind="surface_dir_from_target", old="vec3 ray = normalize(P.xyz - LP.xyz);",
             new="vec3 ray = normalize(P.xyz - TP.xyz);", steps=["dir_to_surface"]),
        dict(kind="ramp_over_own_cosine", old="/ (1.0 - u_spot_arc));", new="/ (1.0 - cosA));",
             steps=["spot_ramp"], variant=1),
        dict(kind="light_colour_squared", old="k * NL * u_light_color * u_diffuse_color",
             new="k * NL * u_light_color * u_light_color * u_diffuse_color", steps=["diffuse"]),
    ],
))

TEMPLATES.append(dict(
    family="spot_light",
    styles=["names:portuguese", "out_params_pair", "declarations_at_top", "ifdef_debug_branch", "accumulate:+="],
    text="""
#version 330 core
// #define DEBUG_CONE
""" + SPOT_INPUTS + """
out vec4 frag_color;

// the hard edge and the soft one, both
void cone(vec3 axis, vec3 dir, float cosCut, out float duro, out float suave)
{
    float c = dot(axis, dir);
    duro = c >= cosCut ? 1.0 : 0.0;
    suave = clamp((c - cosCut) / (1.0 - cosCut), 0.0, 1.0);
}

void main()
{
    vec3 normalV, paraLuz, eixo, paraPonto;
    float difuso, duro, suave, fator;

    normalV = normalize(v_normal);
    paraLuz = normalize(u_light_position - v_position);
    eixo = normalize(u_spot_target - u_light_position);
    paraPonto = normalize(v_position - u_light_position);

    difuso = max(dot(normalV, paraLuz), 0.0);
    cone(eixo, paraPonto, u_spot_arc, duro, suave);
    fator = u_smooth ? suave : duro;

#ifdef DEBUG_CONE
    frag_color = vec4(vec3(fator), 1.0);
    return;
#endif
    vec3 cor = u_ambient * u_diffuse_color;
    cor += fator * difuso * u_light_color * u_diffuse_color;
    frag_color = vec4(cor, 1.0);
}
""",
    bugs=[
        dict(kind="out_args_swapped", old="cone(eixo, paraPonto, u_spot_arc, duro, suave);",
             new="cone(eixo, paraPonto, u_spot_arc, suave, duro);", steps=["spot_factor"],
             note="the soft edge lands in duro and the hard one in suave"),
        dict(kind="rolloff_lower_clamp_missing", old="suave = clamp((c - cosCut) / (1.0 - cosCut), 0.0, 1.0);",
             new="suave = min((c - cosCut) / (1.0 - cosCut), 1.0);", steps=["spot_rolloff"], variant=1),
        dict(kind="light_dir_reused_for_surface", old="paraPonto = normalize(v_position - u_light_position);",
             new="paraPonto = paraLuz;", steps=["dir_to_surface"], note="the direction to the light, the wrong way"),
    ],
))

TEMPLATES.append(dict(
    family="spot_light",
    styles=["names:italian", "while_over_array", "array_length_method", "struct_constructor_return",
            "negated_vector"],
    text="""
#version 330 core
""" + SPOT_INPUTS + """
out vec4 frag_color;

struct Cono { float duro; float morbido; };

Cono valuta(vec3 asse, vec3 raggio, float soglia)
{
    float c = dot(asse, raggio);
    float duro = c < soglia ? 0.0 : 1.0;
    float morbido = clamp((c - soglia) / (1.0 - soglia), 0.0, 1.0);
    return Cono(duro, morbido);
}

void main()
{
    vec3 posizioni[1] = vec3[](u_light_position);
    vec3 n = normalize(v_normal);
    vec3 colore = u_ambient * u_diffuse_color;
    int i = 0;
    while (i < posizioni.length()) {
        vec3 daLuce = v_position - posizioni[i];
        vec3 raggio = normalize(daLuce);
        vec3 versoLuce = -raggio;
        float lambert = max(dot(n, versoLuce), 0.0);
        vec3 asse = normalize(u_spot_target - posizioni[i]);
        Cono k = valuta(asse, raggio, u_spot_arc);
        float f = u_smooth ? k.morbido : k.duro;
        colore += f * lambert * u_light_color * u_diffuse_color;
        ++i;
    }
    frag_color = vec4(colore, 1.0);
}
""",
    bugs=[
        dict(kind="struct_fields_swapped", old="return Cono(duro, morbido);", new="return Cono(morbido, duro);",
             steps=["spot_factor"], note="the constructor's arguments in the wrong order"),
        dict(kind="axis_from_surface", old="normalize(u_spot_target - posizioni[i])",
             new="normalize(u_spot_target - v_position)", steps=["spot_dir"], variant=1),
        dict(kind="surface_dir_for_light", old="max(dot(n, versoLuce), 0.0)", new="max(dot(n, raggio), 0.0)",
             steps=["n_dot_l"], note="the ray from the light read where the direction to the light belongs"),
    ],
))

# --------------------------------------------------------------------------------------------------------- bump_map

TEMPLATES.append(dict(
    family="bump_map",
    styles=["names:letters", "mix_expansion", "ifdef_flip_green", "vec2_of_cosines", "vec4_output_local"],
    text="""
#version 330 core
// #define FLIP_GREEN   // for DirectX-style normal maps
""" + BUMP_INPUTS + """
out vec4 frag_color;

void main()
{
    vec4 texel = texture(u_normal_map, v_uv);
    vec3 nTS = mix(vec3(-1.0), vec3(1.0), texel.rgb);
#ifdef FLIP_GREEN
    nTS.g = -nTS.g;
#endif
    vec3 N = normalize(nTS);
    vec3 L = normalize(v_light_dir);
    vec3 E = normalize(v_eye_dir);
    vec3 H = normalize(L + E);
    vec2 nd = max(vec2(dot(L, N), dot(N, H)), 0.0);
    float sp = nd.x > 0.0 ? pow(nd.y, u_shininess) : 0.0;
    vec4 outc = vec4(nd.x * v_color.rgb + sp * u_specular_color, v_color.a);
    frag_color = outc;
}
""",
    bugs=[
        dict(kind="normal_channels_bgr", old="texel.rgb);", new="texel.bgr);", steps=["bump_texel"],
             note="the normal map's channels read in the wrong order"),
        dict(kind="mix_bounds_swapped", old="mix(vec3(-1.0), vec3(1.0), texel.rgb)",
             new="mix(vec3(1.0), vec3(-1.0), texel.rgb)", steps=["bump_normal"], variant=1),
        dict(kind="specular_colour_missing", old="sp * u_specular_color", new="vec3(sp)", steps=["color"],
             note="a white highlight"),
    ],
))

TEMPLATES.append(dict(
    family="bump_map",
    styles=["names:polish", "helper:unpack_componentwise", "out_params_pair", "nested_helper_calls"],
    text="""
#version 330 core
""" + BUMP_INPUTS + """
out vec4 frag_color;

vec3 rozpakuj(vec3 c)
{
    return vec3((c.r - 0.5) * 2.0, (c.g - 0.5) * 2.0, (c.b - 0.5) * 2.0);
}

void oswietlenie(vec3 n, vec3 l, vec3 e, out float rozproszone, out float odbite)
{
    vec3 h = normalize(l + e);
    rozproszone = max(dot(l, n), 0.0);
    odbite = rozproszone > 0.0 ? pow(max(dot(n, h), 0.0), u_shininess) : 0.0;
}

void main()
{
    vec3 n = normalize(rozpakuj(texture(u_normal_map, v_uv).rgb));
    float rozproszone;
    float odbite;
    oswietlenie(n, normalize(v_light_dir), normalize(v_eye_dir), rozproszone, odbite);
    frag_color = vec4(rozproszone * v_color.rgb + odbite * u_specular_color, v_color.a);
}
""",
    bugs=[
        dict(kind="green_sign_flipped", old="(c.g - 0.5) * 2.0", new="(0.5 - c.g) * 2.0", steps=["bump_normal"],
             note="one component's sign wrong"),
        dict(kind="light_eye_args_swapped", old="oswietlenie(n, normalize(v_light_dir), normalize(v_eye_dir),",
             new="oswietlenie(n, normalize(v_eye_dir), normalize(v_light_dir),", steps=["light_vec", "eye_vec"],
             variant=1, note="the half vector is the same, the diffuse part reads the eye"),
        dict(kind="channel_typo", old="(c.b - 0.5) * 2.0", new="(c.r - 0.5) * 2.0", steps=["bump_normal"]),
    ],
))

TEMPLATES.append(dict(
    family="bump_map",
    styles=["names:italian", "globals_written_in_main", "helper:spec(n)", "inversesqrt_in_place", "if_no_braces",
            "scalar_first_expansion"],
    text="""
#version 330 core
""" + BUMP_INPUTS + """
out vec4 frag_color;

vec3 gLuce;    // scritte in main
vec3 gOcchio;

float spec(vec3 n)
{
    vec3 h = gLuce + gOcchio;
    h *= inversesqrt(dot(h, h));
    return pow(max(dot(n, h), 0.0), u_shininess);
}

void main()
{
    gLuce = normalize(v_light_dir);
    gOcchio = normalize(v_eye_dir);
    vec3 t = texture(u_normal_map, v_uv).xyz;
    vec3 n = normalize(2.0 * (t - vec3(0.5)));
    float d = max(dot(gLuce, n), 0.0);
    vec3 c = d * v_color.rgb;
    if (d > 0.0)
        c += spec(n) * u_specular_color;
    frag_color = vec4(c, v_color.a);
}
""",
    bugs=[
        dict(kind="uv_swapped", old="texture(u_normal_map, v_uv)", new="texture(u_normal_map, v_uv.yx)",
             steps=["bump_texel"]),
        dict(kind="texel_as_normal", old="c += spec(n) * u_specular_color;", new="c += spec(t) * u_specular_color;",
             steps=["n_dot_h"], variant=1, note="the raw texel handed to the highlight"),
        dict(kind="length_squared_normalize", old="h *= inversesqrt(dot(h, h));", new="h /= dot(h, h);",
             steps=["half_vec"]),
    ],
))

TEMPLATES.append(dict(
    family="bump_map",
    styles=["names:swedish", "struct_return_into_fields", "divide_by_half_expansion", "vec4_colour_math",
            "alpha_written_apart"],
    text="""
#version 330 core
""" + BUMP_INPUTS + """
out vec4 frag_color;

struct Yta { vec3 n; float ljus; float glans; };

Yta berakna(vec4 texel, vec3 l, vec3 e)
{
    Yta y;
    y.n = normalize((texel.xyz - 0.5) / 0.5);
    vec3 h = normalize(l + e);
    y.ljus = max(dot(l, y.n), 0.0);
    y.glans = y.ljus > 0.0 ? pow(max(dot(y.n, h), 0.0), u_shininess) : 0.0;
    return y;
}

void main()
{
    vec4 texel = texture(u_normal_map, v_uv);
    Yta y = berakna(texel, normalize(v_light_dir), normalize(v_eye_dir));
    vec4 farg = vec4(v_color.rgb, 0.0) * y.ljus + vec4(u_specular_color, 0.0) * y.glans;
    farg.a = v_color.a;
    frag_color = farg;
}
""",
    bugs=[
        dict(kind="alpha_from_texture", old="farg.a = v_color.a;", new="farg.a = texel.a;", steps=["frag_color"]),
        dict(kind="expansion_offset_one", old="(texel.xyz - 0.5) / 0.5", new="(texel.xyz - 1.0) / 0.5",
             steps=["bump_normal"], variant=1, note="the offset of 2t - 1 in (t - o) / 0.5"),
        dict(kind="missing_nh_clamp", old="pow(max(dot(y.n, h), 0.0), u_shininess)",
             new="pow(dot(y.n, h), u_shininess)",
             steps=["n_dot_h"]),
    ],
))

# ------------------------------------------------------------------------------------------ two more, after the rest

TEMPLATES.append(dict(
    family="diffuse",
    styles=["names:japanese", "per_component_loop", "divide_by_length", "max_zero_first_arg"],
    text="""
#version 330 core
""" + DIFFUSE_INPUTS + """
out vec4 frag_color;

void main()
{
    vec3 hosen = v_normal / length(v_normal);
    vec3 hikari = normalize(-u_light_direction);
    float kosain = max(0.0, dot(hosen, hikari));
    vec3 iro = vec3(0.0);
    for (int c = 0; c < 3; ++c) {
        iro[c] = kosain * u_light_diffuse[c] * u_material_diffuse[c];
    }
    frag_color = vec4(iro, 1.0);
}
""",
    bugs=[
        dict(kind="loop_bound_off_by_one", old="for (int c = 0; c < 3; ++c) {", new="for (int c = 0; c < 2; ++c) {",
             steps=["diffuse"], note="the blue channel is never written"),
        dict(kind="light_colour_one_channel", old="kosain * u_light_diffuse[c] * u_material_diffuse[c]",
             new="kosain * u_light_diffuse.r * u_material_diffuse[c]", steps=["diffuse"], variant=1),
        dict(kind="normal_by_light_length", old="vec3 hosen = v_normal / length(v_normal);",
             new="vec3 hosen = v_normal / length(u_light_direction);", steps=["normal"]),
    ],
))

TEMPLATES.append(dict(
    family="blinn_phong",
    styles=["function_like_macros", "vec4_packing:position+shininess", "names:caps", "nested_macro_calls"],
    text="""
#version 330 core
#define SAT(x) max((x), 0.0)
#define DIR(from, to) normalize((to) - (from))
#define HALF(a, b) normalize((a) + (b))
""" + LIT_INPUTS + """
out vec4 frag_color;

void main()
{
    vec4 LPS = vec4(u_light_position, u_shininess);   // xyz: the light, w: the exponent
    vec3 N = normalize(v_normal);
    vec3 L = DIR(v_position, LPS.xyz);
    vec3 V = DIR(v_position, u_eye_position);
    vec3 H = HALF(L, V);
    float NL = SAT(dot(N, L));
    float NH = SAT(dot(N, H));
    float S = NL > 0.0 ? pow(NH, LPS.w) : 0.0;
    vec3 C = u_ambient * u_diffuse_color + NL * u_light_color * u_diffuse_color + S * u_light_color * u_specular_color;
    frag_color = vec4(C, 1.0);
}
""",
    bugs=[
        dict(kind="exponent_from_wrong_component", old="pow(NH, LPS.w)", new="pow(NH, LPS.z)", steps=["spec_power"],
             note="the light's z read as the exponent"),
        dict(kind="eye_position_in_half", old="vec3 H = HALF(L, V);", new="vec3 H = HALF(L, u_eye_position);",
             steps=["half_vector"], variant=1, note="the eye's position, not the direction to it"),
        dict(kind="l_dot_h", old="float NH = SAT(dot(N, H));", new="float NH = SAT(dot(L, H));", steps=["n_dot_h"]),
    ],
))

TEMPLATES.append(dict(
    family="spot_light",
    styles=["names:turkish", "bool_arithmetic_select", "helper:isikYonu", "accumulate:+="],
    text="""
#version 330 core
""" + SPOT_INPUTS + """
out vec4 frag_color;

vec3 isikYonu(vec3 p) { return normalize(u_light_position - p); }

void main()
{
    vec3 n = normalize(v_normal);
    vec3 l = isikYonu(v_position);
    vec3 eksen = normalize(u_spot_target - u_light_position);
    float lambert = max(dot(n, l), 0.0);
    float kosinus = dot(eksen, normalize(v_position - u_light_position));
    float keskin = kosinus < u_spot_arc ? 0.0 : 1.0;
    float yumusak = clamp((kosinus - u_spot_arc) / (1.0 - u_spot_arc), 0.0, 1.0);
    float koni = float(u_smooth) * yumusak + float(!u_smooth) * keskin;
    vec3 renk = u_ambient * u_diffuse_color;
    renk += koni * lambert * u_light_color * u_diffuse_color;
    frag_color = vec4(renk, 1.0);
}
""",
    bugs=[
        dict(kind="select_weight_not_negated", old="float(!u_smooth) * keskin", new="float(u_smooth) * keskin",
             steps=["spot_factor"], note="both edges where smooth, none where hard"),
        dict(kind="cos_of_cosine", old="kosinus < u_spot_arc ?", new="kosinus < cos(u_spot_arc) ?",
             steps=["spot_cutoff"], variant=1, note="the cosine taken of what is a cosine already"),
        dict(kind="spot_axis_for_light", old="float lambert = max(dot(n, l), 0.0);",
             new="float lambert = max(dot(n, -eksen), 0.0);", steps=["n_dot_l"],
             note="the spot's axis read where the direction to the light belongs"),
    ],
))

TEMPLATES.append(dict(
    family="bump_map",
    styles=["names:abbrev", "expansion_scale_dropped", "st_swizzle", "vec3_of_scalar"],
    text="""
#version 330 core
""" + BUMP_INPUTS + """
out vec4 frag_color;

void main()
{
    vec3 nm = texture(u_normal_map, v_uv.st).xyz;
    vec3 N = normalize(nm - 0.5);   // the * 2 of the expansion goes away in normalize
    vec3 Ld = normalize(v_light_dir);
    vec3 Ed = normalize(v_eye_dir);
    vec3 Hd = normalize(Ld + Ed);
    float nl = max(dot(Ld, N), 0.0);
    float nh = max(dot(N, Hd), 0.0);
    float sp = nl > 0.0 ? pow(nh, u_shininess) : 0.0;
    vec3 col = vec3(nl) * v_color.rgb + vec3(sp) * u_specular_color;
    frag_color = vec4(col, v_color.a);
}
""",
    bugs=[
        dict(kind="uv_t_flipped", old="v_uv.st", new="vec2(v_uv.s, 1.0 - v_uv.t)", steps=["bump_texel"]),
        dict(kind="normal_half_length", old="vec3 N = normalize(nm - 0.5);", new="vec3 N = nm - 0.5;",
             steps=["normal"], variant=1, note="the scale dropped and the normalize with it"),
        dict(kind="reflect_for_half", old="vec3 Hd = normalize(Ld + Ed);", new="vec3 Hd = reflect(-Ld, N);",
             steps=["half_vec"], note="Phong's reflection where Blinn's half vector belongs"),
    ],
))

TEMPLATES.append(dict(
    family="phong",
    styles=["names:terse", "const_in_params", "early_return_in_helper", "array_of_terms_summed", "const_int_indices"],
    text="""
#version 330 core
""" + LIT_INPUTS + """
out vec4 frag_color;

float phongSpec(const in vec3 n, const in vec3 l, const in vec3 v, const in float e)
{
    if (dot(n, l) <= 0.0) return 0.0;
    vec3 r = reflect(-l, n);
    return pow(max(dot(r, v), 0.0), e);
}

void main()
{
    const int AMB = 0, DIF = 1, SPE = 2;
    vec3 n = normalize(v_normal);
    vec3 l = normalize(u_light_position - v_position);
    vec3 v = normalize(u_eye_position - v_position);
    vec3 parts[3];
    parts[AMB] = u_ambient * u_diffuse_color;
    parts[DIF] = max(dot(n, l), 0.0) * u_light_color * u_diffuse_color;
    parts[SPE] = phongSpec(n, l, v, u_shininess) * u_light_color * u_specular_color;
    vec3 sum = vec3(0.0);
    for (int i = 0; i < 3; i++) sum += parts[i];
    frag_color = vec4(sum, 1.0);
}
""",
    bugs=[
        dict(kind="loop_starts_at_one", old="for (int i = 0; i < 3; i++)", new="for (int i = 1; i < 3; i++)",
             steps=["color"], note="the ambient part at index 0 is never added"),
        dict(kind="light_view_args_swapped", old="phongSpec(n, l, v, u_shininess)",
             new="phongSpec(n, v, l, u_shininess)",
             steps=["reflect_dir", "spec_power"], variant=1,
             note="R.V is symmetric in L and V; the guard tests N.V instead of N.L"),
        dict(kind="view_from_light", old="vec3 v = normalize(u_eye_position - v_position);",
             new="vec3 v = normalize(u_eye_position - u_light_position);", steps=["view_dir"]),
    ],
))
