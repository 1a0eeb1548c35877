"""The hand-written submissions of bench/class_hand.py: one template per student, the mistakes typed into them.

TEMPLATES is a list of {family, styles (the ways of writing, for the manifest's transforms), text (the GLSL),
inputs (each paper input's name in the text where it is not the bundled one; a struct member as `light.position`),
variants (1: the text alone, 2 (default): also with RENAMES[family] applied), bugs}. Each bug is {kind, old, new,
steps (the bundled shader's steps whose operation it alters), note, variant (0: the text as written, 1: the
renamed one)}: `old` must occur once in the text and is replaced by `new`.
"""

from __future__ import annotations

#: the second submission of a template: its inputs, uniforms and output under another student's names
RENAMES = {
    "blinn_phong": {"u_light_position": "lightPos", "u_light_color": "lightColor", "u_eye_position": "camPos",
                    "u_ambient": "ambientLight", "u_diffuse_color": "matDiffuse", "u_specular_color": "matSpecular",
                    "u_shininess": "matShininess", "v_normal": "vNormal", "v_position": "vPos",
                    "frag_color": "fragColor"},
    "diffuse": {"u_light_direction": "lightDirection", "u_light_diffuse": "lightColour",
                "u_material_diffuse": "albedo", "v_normal": "fNormal", "frag_color": "FragColor"},
    "spot_light": {"u_light_position": "lightPos", "u_spot_target": "spotTarget", "u_spot_arc": "cutoff",
                   "u_smooth": "softEdge", "u_light_color": "lightColor", "u_ambient": "globalAmbient",
                   "u_diffuse_color": "surfaceColor", "v_position": "worldPos", "v_normal": "worldNormal",
                   "frag_color": "color_out"},
    "bump_map": {"v_uv": "texCoord", "v_light_dir": "tsLightDir", "v_eye_dir": "tsEyeDir", "v_color": "passcolor",
                 "u_normal_map": "normalMap", "u_specular_color": "specColor", "u_shininess": "specExponent",
                 "frag_color": "fragColour"},
}
RENAMES["phong"] = RENAMES["blinn_phong"]

BLINN_UNIFORMS = """
in vec3 v_normal;
in vec3 v_position;

uniform vec3 u_light_position;
uniform vec3 u_light_color;
uniform vec3 u_eye_position;
uniform vec3 u_ambient;
uniform vec3 u_diffuse_color;
uniform vec3 u_specular_color;
uniform float u_shininess;

out vec4 frag_color;
"""

SPOT_UNIFORMS = """
in vec3 v_normal;
in vec3 v_position;

uniform vec3 u_light_position;
uniform vec3 u_spot_target;
uniform float u_spot_arc;
uniform bool u_smooth;
uniform vec3 u_light_color;
uniform vec3 u_ambient;
uniform vec3 u_diffuse_color;

out vec4 frag_color;
"""

BUMP_UNIFORMS = """
in vec2 v_uv;
in vec3 v_light_dir;
in vec3 v_eye_dir;
in vec4 v_color;

uniform sampler2D u_normal_map;
uniform vec3 u_specular_color;
uniform float u_shininess;

out vec4 frag_color;
"""

DIFFUSE_UNIFORMS = """
in vec3 v_normal;

uniform vec3 u_light_direction;
uniform vec3 u_light_diffuse;
uniform vec3 u_material_diffuse;

out vec4 frag_color;
"""

TEMPLATES: list[dict] = []

# ------------------------------------------------------------------------------------------------------ blinn_phong

TEMPLATES.append(dict(
    family="blinn_phong",
    styles=["accumulate:+=", "if_block", "names:letters", "normalize_in_place", "comments"],
    text="""
#version 330 core
// Lab 4 - Blinn-Phong
// one point light, everything in world space
""" + BLINN_UNIFORMS + """
void main()
{
    // the vectors we need
    vec3 N = normalize(v_normal);
    vec3 L = u_light_position - v_position;
    L = normalize(L);
    vec3 V = normalize(u_eye_position - v_position);
    vec3 H = normalize(L + V);     // Blinn's half vector

    float NdotL = max(dot(N, L), 0.0);
    float NdotH = max(dot(N, H), 0.0);

    // start with the ambient part and add the rest
    vec3 result = u_ambient * u_diffuse_color;
    result += NdotL * u_light_color * u_diffuse_color;
    if (NdotL > 0.0) {
        result += pow(NdotH, u_shininess) * u_light_color * u_specular_color;
    }

    frag_color = vec4(result, 1.0);
}
""",
    bugs=[
        dict(kind="flipped_view", old="normalize(u_eye_position - v_position)",
             new="normalize(v_position - u_eye_position)", steps=["view_dir"]),
        dict(kind="ambient_no_material", old="vec3 result = u_ambient * u_diffuse_color;",
             new="vec3 result = u_ambient;", steps=["ambient"], variant=1),
        dict(kind="guard_never_fails", old="if (NdotL > 0.0) {", new="if (NdotL >= 0.0) {", steps=["spec_power"],
             note="the guard on the clamped cosine is always true"),
    ],
))

TEMPLATES.append(dict(
    family="blinn_phong",
    styles=["struct_locals:Light+Material", "helper:shade(Light,Material)", "prototype", "inversesqrt",
            "struct_constructor"],
    text="""
#version 330 core

struct Light {
    vec3 position;
    vec3 color;
};

struct Material {
    vec3 diffuse;
    vec3 specular;
    float shininess;
};
""" + BLINN_UNIFORMS + """
vec3 shade(Light L, Material M, vec3 n, vec3 p, vec3 eye);

void main() {
    Light light;
    light.position = u_light_position;
    light.color = u_light_color;
    Material mat = Material(u_diffuse_color, u_specular_color, u_shininess);

    vec3 n = v_normal * inversesqrt(dot(v_normal, v_normal));
    vec3 ambient = u_ambient * mat.diffuse;
    frag_color = vec4(ambient + shade(light, mat, n, v_position, u_eye_position), 1.0);
}

// diffuse + specular of one light
vec3 shade(Light L, Material M, vec3 n, vec3 p, vec3 eye)
{
    vec3 toLight = normalize(L.position - p);
    vec3 toEye = normalize(eye - p);
    vec3 halfway = normalize(toLight + toEye);
    float lambert = max(dot(n, toLight), 0.0);
    float blinn = max(dot(n, halfway), 0.0);
    vec3 d = lambert * L.color * M.diffuse;
    float s = 0.0;
    if (lambert > 0.0) s = pow(blinn, M.shininess);
    return d + s * L.color * M.specular;
}
""",
    bugs=[
        dict(kind="half_l_minus_v", old="normalize(toLight + toEye)", new="normalize(toLight - toEye)",
             steps=["half_vector"]),
        dict(kind="light_pos_as_dir", old="normalize(L.position - p)", new="normalize(L.position)",
             steps=["light_dir"], variant=1),
        dict(kind="hardcoded_exponent", old="pow(blinn, M.shininess)", new="pow(blinn, 32.0)",
             steps=["spec_power"], note="the default shininess 32"),
    ],
))

TEMPLATES.append(dict(
    family="blinn_phong",
    styles=["names:german", "define_uniform", "const_local", "helper_vec4", "one_line_statements",
            "split_expression", "uniforms_on_one_line"],
    text="""
#version 330 core
#define GLANZ u_shininess

in vec3 v_normal;
in vec3 v_position;
uniform vec3 u_light_position; uniform vec3 u_light_color;
uniform vec3 u_eye_position;
uniform vec3 u_ambient;
uniform vec3 u_diffuse_color; uniform vec3 u_specular_color;
uniform float u_shininess;
out vec4 frag_color;

// Beleuchtung nach Blinn-Phong
vec4 beleuchtung(vec3 normale, vec3 licht, vec3 blick) {
    const float null = 0.0;
    vec3 mitte = normalize(licht + blick);
    float diffus = max(dot(normale, licht), null);
    float glanz = max(dot(normale, mitte), null);
    float spekular = diffus > null ? pow(glanz, GLANZ) : null;
    vec3 farbe = u_ambient * u_diffuse_color
               + diffus * u_light_color * u_diffuse_color
               + spekular * u_light_color * u_specular_color;
    return vec4(farbe, 1.0);
}

void main() {
    vec3 n = normalize(v_normal); vec3 l = normalize(u_light_position - v_position);
    vec3 v = normalize(u_eye_position - v_position);
    frag_color = beleuchtung(n, l, v);
}
""",
    bugs=[
        dict(kind="missing_normalize", old="vec3 n = normalize(v_normal);", new="vec3 n = v_normal;",
             steps=["normal"]),
        dict(kind="diffuse_in_specular", old="spekular * u_light_color * u_specular_color",
             new="spekular * u_light_color * u_diffuse_color", steps=["specular"], variant=1),
        dict(kind="alpha_from_diffuse", old="return vec4(farbe, 1.0);", new="return vec4(farbe, diffus);",
             steps=["frag_color"]),
    ],
))

TEMPLATES.append(dict(
    family="blinn_phong",
    styles=["for_one_light", "declarations_far", "inversesqrt_in_place", "accumulate:+=", "if_block"],
    text="""
#version 330 core
const int NUM_LIGHTS = 1;
""" + BLINN_UNIFORMS + """
void main() {
    vec3 n, l, v, h;
    float ndl, ndh, spec;
    vec3 total;

    n = normalize(v_normal);
    v = u_eye_position - v_position;
    v = normalize(v);
    total = u_ambient * u_diffuse_color;

    for (int i = 0; i < NUM_LIGHTS; i++) {
        l = u_light_position - v_position;
        l *= inversesqrt(dot(l, l));
        h = normalize(l + v);

        ndl = max(dot(n, l), 0.0);
        ndh = max(dot(n, h), 0.0);
        spec = 0.0;
        if (ndl > 0.0) {
            spec = pow(ndh, u_shininess);
        }

        total += ndl * u_light_color * u_diffuse_color;
        total += spec * u_light_color * u_specular_color;
    }

    frag_color = vec4(total, 1.0);
}
""",
    bugs=[
        dict(kind="light_pos_as_dir", old="l = u_light_position - v_position;", new="l = u_light_position;",
             steps=["light_dir"]),
        dict(kind="half_not_normalized", old="h = normalize(l + v);", new="h = l + v;", steps=["half_vector"],
             variant=1),
        dict(kind="light_colour_missing", old="total += ndl * u_light_color * u_diffuse_color;",
             new="total += ndl * u_diffuse_color;", steps=["diffuse"]),
    ],
))

TEMPLATES.append(dict(
    family="blinn_phong",
    styles=["names:wi_wo", "vec4_position_swizzle", "step_guard", "split_expression", "write_components"],
    text="""
#version 330 core
""" + BLINN_UNIFORMS + """
void main() {
    vec4 P = vec4(v_position, 1.0);
    vec3 nrm = normalize(v_normal.xyz);

    vec3 wi = normalize(u_light_position - P.xyz);   // to the light
    vec3 wo = normalize(u_eye_position - P.xyz);     // to the eye
    vec3 wh = normalize(wi + wo);

    float cosI = max(dot(nrm, wi), 0.0);
    float cosH = max(dot(nrm, wh), 0.0);

    // no highlight when the light is behind the surface
    float specAmt = pow(cosH, u_shininess)
                  * step(0.0, dot(nrm, wi));

    vec3 amb  = u_ambient * u_diffuse_color;
    vec3 diff = cosI * u_light_color * u_diffuse_color;
    vec3 spc  = specAmt * u_light_color * u_specular_color;

    frag_color.rgb = amb + diff + spc;
    frag_color.a = 1.0;
}
""",
    bugs=[
        dict(kind="step_on_clamped", old="* step(0.0, dot(nrm, wi));", new="* step(0.0, cosI);",
             steps=["spec_power"], note="step of the clamped cosine is always 1"),
        dict(kind="light_not_normalized", old="vec3 wi = normalize(u_light_position - P.xyz);",
             new="vec3 wi = u_light_position - P.xyz;", steps=["light_dir"], variant=1),
        dict(kind="ambient_left_out", old="frag_color.rgb = amb + diff + spc;", new="frag_color.rgb = diff + spc;",
             steps=["color"]),
    ],
))

# ------------------------------------------------------------------------------------------------------------ phong

TEMPLATES.append(dict(
    family="phong",
    styles=["names:french", "if_block", "accumulate:+=", "inline:r_dot_v"],
    text="""
#version 330 core
// TP eclairage : modele de Phong
""" + BLINN_UNIFORMS + """
void main() {
    vec3 normale = normalize(v_normal);
    vec3 versLumiere = normalize(u_light_position - v_position);
    vec3 versOeil = normalize(u_eye_position - v_position);
    vec3 reflet = reflect(-versLumiere, normale);

    float diffus = max(dot(normale, versLumiere), 0.0);
    float speculaire = 0.0;
    if (diffus > 0.0) {
        speculaire = pow(max(dot(reflet, versOeil), 0.0), u_shininess);
    }

    vec3 couleur = u_ambient * u_diffuse_color;
    couleur += diffus * u_light_color * u_diffuse_color;
    couleur += speculaire * u_light_color * u_specular_color;

    frag_color = vec4(couleur, 1.0);
}
""",
    bugs=[
        dict(kind="reflect_sign", old="reflect(-versLumiere, normale)", new="reflect(versLumiere, normale)",
             steps=["reflect_dir"]),
        dict(kind="r_dot_l", old="max(dot(reflet, versOeil), 0.0)", new="max(dot(reflet, versLumiere), 0.0)",
             steps=["r_dot_v"], variant=1),
        dict(kind="ambient_left_out", old="vec3 couleur = u_ambient * u_diffuse_color;",
             new="vec3 couleur = vec3(0.0);", steps=["color"]),
    ],
))

TEMPLATES.append(dict(
    family="phong",
    styles=["struct_uniforms:Light+Material", "helper_vec4", "in_params", "call_in_main"],
    inputs={"u_light_position": "light.position", "u_light_color": "light.color", "u_eye_position": "eyePos",
            "u_ambient": "sceneAmbient", "u_diffuse_color": "material.diffuse",
            "u_specular_color": "material.specular", "u_shininess": "material.shininess"},
    variants=1,
    text="""
#version 330 core

struct Light { vec3 position; vec3 color; };
struct Material { vec3 diffuse; vec3 specular; float shininess; };

in vec3 v_normal;
in vec3 v_position;

uniform Light light;
uniform Material material;
uniform vec3 eyePos;
uniform vec3 sceneAmbient;

out vec4 frag_color;

vec4 phong(in Light L, in Material M, in vec3 N, in vec3 P, in vec3 E)
{
    vec3 Ld = normalize(L.position - P);
    vec3 Vd = normalize(E - P);
    vec3 R = reflect(-Ld, N);
    float kd = max(dot(N, Ld), 0.0);
    float ks = kd > 0.0 ? pow(max(dot(R, Vd), 0.0), M.shininess) : 0.0;
    vec3 c = sceneAmbient * M.diffuse + kd * L.color * M.diffuse + ks * L.color * M.specular;
    return vec4(c, 1.0);
}

void main() {
    frag_color = phong(light, material, normalize(v_normal), v_position, eyePos);
}
""",
    bugs=[
        dict(kind="reflect_sign", old="reflect(-Ld, N)", new="reflect(Ld, N)", steps=["reflect_dir"]),
        dict(kind="specular_no_light", old="ks * L.color * M.specular", new="ks * M.specular", steps=["specular"]),
        dict(kind="raw_normal_passed", old="phong(light, material, normalize(v_normal), v_position, eyePos)",
             new="phong(light, material, v_normal, v_position, eyePos)", steps=["normal"]),
    ],
))

TEMPLATES.append(dict(
    family="phong",
    styles=["for_one_light", "temp_reused", "inversesqrt_in_place", "declarations_far", "normalize_in_place"],
    text="""
#version 330 core
""" + BLINN_UNIFORMS + """
void main() {
    vec3 n = v_normal;
    n = normalize(n);
    vec3 eye = normalize(u_eye_position - v_position);

    vec3 tmp;            // first the light direction, then its mirror image
    vec3 sum = u_ambient * u_diffuse_color;
    float cosine, highlight;

    for (int k = 0; k < 1; ++k) {
        tmp = u_light_position - v_position;
        tmp *= inversesqrt(dot(tmp, tmp));
        cosine = max(dot(n, tmp), 0.0);

        tmp = reflect(-tmp, n);
        highlight = max(dot(tmp, eye), 0.0);
        highlight = cosine > 0.0 ? pow(highlight, u_shininess) : 0.0;

        sum += cosine * u_light_color * u_diffuse_color;
        sum += highlight * u_light_color * u_specular_color;
    }
    frag_color = vec4(sum, 1.0);
}
""",
    bugs=[
        dict(kind="reflect_sign", old="tmp = reflect(-tmp, n);", new="tmp = reflect(tmp, n);",
             steps=["reflect_dir"], variant=1),
        dict(kind="flipped_view", old="normalize(u_eye_position - v_position)",
             new="normalize(v_position - u_eye_position)", steps=["view_dir"]),
        dict(kind="missing_nl_clamp", old="cosine = max(dot(n, tmp), 0.0);", new="cosine = dot(n, tmp);",
             steps=["n_dot_l"]),
    ],
))

TEMPLATES.append(dict(
    family="phong",
    styles=["names:german", "define_uniform", "helper:reflect", "declaration_list", "clamp_for_max",
            "one_line_statements", "split_expression", "swizzle_rgb"],
    text="""
#version 330 core
#define KS u_specular_color
#define KD u_diffuse_color
#define EXPO u_shininess
""" + BLINN_UNIFORMS + """
// Spiegelung des Lichtstrahls
vec3 spiegel(vec3 l, vec3 n) { return reflect(-l, n); }

void main() {
    vec3 N = normalize(v_normal), L = normalize(u_light_position - v_position), V = normalize(u_eye_position - v_position);
    vec3 R = spiegel(L, N);
    float lambert = clamp(dot(N, L), 0.0, 1.0);
    float rv = clamp(dot(R, V), 0.0, 1.0);

    float glanz = 0.0; if (lambert > 0.0) glanz = pow(rv, EXPO);
    vec3 farbe = u_ambient * KD +
                 lambert * u_light_color * KD +
                 glanz * u_light_color * KS;
    frag_color = vec4(farbe.rgb, 1.0);
}
""",
    bugs=[
        dict(kind="diffuse_in_specular", old="#define KS u_specular_color", new="#define KS u_diffuse_color",
             steps=["specular"], note="the macro names the diffuse colour"),
        dict(kind="reflect_args_swapped", old="vec3 R = spiegel(L, N);", new="vec3 R = spiegel(N, L);",
             steps=["reflect_dir"], variant=1),
        dict(kind="light_colour_missing", old="lambert * u_light_color * KD +", new="lambert * KD +",
             steps=["diffuse"]),
    ],
))

TEMPLATES.append(dict(
    family="phong",
    styles=["names:long", "helper_out_param", "if_no_braces", "const_local", "comments"],
    text="""
#version 330 core
/*
 * Phong reflection model
 * ambient + diffuse + specular
 */
""" + BLINN_UNIFORMS + """
void lightingVectors(in vec3 position, out vec3 toLight, out vec3 toViewer)
{
    toLight = normalize(u_light_position - position);
    toViewer = normalize(u_eye_position - position);
}

void main()
{
    const vec3 white = vec3(1.0);

    vec3 surfaceNormal = normalize(v_normal);
    vec3 lightDirection, viewDirection;
    lightDirection = vec3(0.0);
    viewDirection = vec3(0.0);
    lightingVectors(v_position, lightDirection, viewDirection);

    vec3 reflectedLight = reflect(-lightDirection, surfaceNormal);
    float diffuseFactor = max(dot(surfaceNormal, lightDirection), 0.0);
    float specularAngle = max(dot(reflectedLight, viewDirection), 0.0);

    float specularFactor = 0.0;
    if (diffuseFactor > 0.0)
        specularFactor = pow(specularAngle, u_shininess);

    vec3 ambientTerm = u_ambient * u_diffuse_color;
    vec3 diffuseTerm = diffuseFactor * u_light_color * u_diffuse_color;
    vec3 specularTerm = specularFactor * u_light_color * u_specular_color * white;

    frag_color = vec4(ambientTerm + diffuseTerm + specularTerm, 1.0);
}
""",
    bugs=[
        dict(kind="view_from_origin", old="toViewer = normalize(u_eye_position - position);",
             new="toViewer = normalize(u_eye_position);", steps=["view_dir"]),
        dict(kind="missing_nl_guard", old="if (diffuseFactor > 0.0)", new="if (specularAngle > 0.0)",
             steps=["spec_power"], variant=1),
        dict(kind="pow_as_product", old="pow(specularAngle, u_shininess)", new="specularAngle * u_shininess",
             steps=["spec_power"]),
    ],
))

# ---------------------------------------------------------------------------------------------------------- diffuse

TEMPLATES.append(dict(
    family="diffuse",
    styles=["accumulate:*=", "clamp_for_max", "normalize_in_place", "names:letters", "comments"],
    text="""
#version 330 core
// Exercise 2: Lambert with a directional light
""" + DIFFUSE_UNIFORMS + """
void main() {
    vec3 n = normalize(v_normal);
    vec3 l = -u_light_direction;   // now it points at the light
    l = normalize(l);

    float lambert = clamp(dot(n, l), 0.0, 1.0);

    vec3 c = u_light_diffuse;
    c *= u_material_diffuse;
    c *= lambert;

    frag_color = vec4(c, 1.0);
}
""",
    bugs=[
        dict(kind="flipped_light", old="vec3 l = -u_light_direction;", new="vec3 l = u_light_direction;",
             steps=["light_dir"]),
        dict(kind="alpha_from_lambert", old="frag_color = vec4(c, 1.0);", new="frag_color = vec4(c, lambert);",
             steps=["frag_color"], variant=1),
    ],
))

TEMPLATES.append(dict(
    family="diffuse",
    styles=["struct_uniforms:DirLight", "prototype", "helper:lambert", "inversesqrt"],
    inputs={"u_light_direction": "sun.direction", "u_light_diffuse": "sun.diffuse", "u_material_diffuse": "kd"},
    text="""
#version 330 core

struct DirLight {
    vec3 direction;   // light -> scene
    vec3 diffuse;
};

in vec3 v_normal;
uniform DirLight sun;
uniform vec3 kd;
out vec4 frag_color;

float lambert(vec3 N, vec3 L);

void main()
{
    vec3 N = v_normal * inversesqrt(dot(v_normal, v_normal));
    vec3 L = normalize(-sun.direction);
    vec3 result = lambert(N, L) * sun.diffuse * kd;
    frag_color = vec4(result, 1.0);
}

float lambert(vec3 N, vec3 L)
{
    return max(dot(N, L), 0.0);
}
""",
    bugs=[
        dict(kind="missing_nl_clamp", old="return max(dot(N, L), 0.0);", new="return dot(N, L);",
             steps=["n_dot_l"]),
        dict(kind="wrong_normalize", old="inversesqrt(dot(v_normal, v_normal))", new="inversesqrt(length(v_normal))",
             steps=["normal"], variant=1, note="the inverse square root of the length, not of its square"),
    ],
))

TEMPLATES.append(dict(
    family="diffuse",
    styles=["names:german", "define_uniform", "step_guard", "one_line_statements", "temp_reused"],
    text="""
#version 330 core
#define LICHTFARBE u_light_diffuse
""" + DIFFUSE_UNIFORMS + """
void main() {
    vec3 normale = normalize(v_normal); vec3 richtung = normalize(-u_light_direction);
    float winkel = dot(normale, richtung);
    winkel = winkel * step(0.0, winkel);    // negativ -> 0
    vec3 licht = winkel * LICHTFARBE * u_material_diffuse;
    frag_color = vec4(licht, 1.0);
}
""",
    bugs=[
        dict(kind="step_reversed", old="winkel * step(0.0, winkel)", new="winkel * step(winkel, 0.0)",
             steps=["n_dot_l"]),
        dict(kind="light_not_normalized", old="vec3 richtung = normalize(-u_light_direction);",
             new="vec3 richtung = -u_light_direction;", steps=["light_dir"], variant=1),
    ],
))

TEMPLATES.append(dict(
    family="diffuse",
    styles=["early_return", "vec4_colour_swizzle", "names:classic"],
    text="""
#version 330 core
""" + DIFFUSE_UNIFORMS + """
void main() {
    vec3 N = normalize(v_normal);
    vec3 toLight = normalize(-u_light_direction);

    float NdotL = dot(N, toLight);
    if (NdotL <= 0.0) {
        frag_color = vec4(0.0, 0.0, 0.0, 1.0);
        return;
    }

    vec4 albedo = vec4(u_material_diffuse, 1.0);
    vec4 light = vec4(u_light_diffuse, 1.0);
    frag_color = vec4((NdotL * light * albedo).rgb, 1.0);
}
""",
    bugs=[
        dict(kind="alpha_from_lambert", old="frag_color = vec4((NdotL * light * albedo).rgb, 1.0);",
             new="frag_color = NdotL * light * albedo;", steps=["frag_color"]),
        dict(kind="flipped_light", old="vec3 toLight = normalize(-u_light_direction);",
             new="vec3 toLight = normalize(u_light_direction);", steps=["light_dir"], variant=1,
             note="the light's direction used as the direction to the light"),
    ],
))

TEMPLATES.append(dict(
    family="diffuse",
    styles=["names:french", "helper_inout", "in_params", "const_global", "accumulate:inout"],
    text="""
#version 330 core
""" + DIFFUSE_UNIFORMS + """
const vec3 NOIR = vec3(0.0);

// ajoute la lumiere diffuse a la couleur
void ajouterDiffus(inout vec3 couleur, in vec3 n, in vec3 l)
{
    float c = max(dot(n, l), 0.0);
    couleur += c * u_light_diffuse * u_material_diffuse;
}

void main()
{
    vec3 couleur = NOIR;
    vec3 n = normalize(v_normal);
    vec3 l = normalize(-u_light_direction);
    ajouterDiffus(couleur, n, l);
    frag_color = vec4(couleur, 1.0);
}
""",
    bugs=[
        dict(kind="raw_normal_passed", old="ajouterDiffus(couleur, n, l);", new="ajouterDiffus(couleur, v_normal, l);",
             steps=["normal"]),
        dict(kind="light_colour_missing", old="couleur += c * u_light_diffuse * u_material_diffuse;",
             new="couleur += c * u_material_diffuse;", steps=["diffuse"], variant=1),
    ],
))

TEMPLATES.append(dict(
    family="diffuse",
    styles=["divide_by_length", "if_clamp_on_one_line", "declarations_far", "swizzle_xyz"],
    text="""
#version 330 core
""" + DIFFUSE_UNIFORMS + """
void main()
{
    vec3 normal;
    vec3 lightDir;
    float d;

    normal = v_normal.xyz;
    normal /= length(normal);

    lightDir = -u_light_direction;
    lightDir = lightDir / length(lightDir);

    d = dot(normal, lightDir);
    if (d < 0.0) d = 0.0;

    frag_color = vec4(d * u_light_diffuse * u_material_diffuse, 1.0);
}
""",
    bugs=[
        dict(kind="guard_wrong_way", old="if (d < 0.0) d = 0.0;", new="if (d > 0.0) d = 0.0;", steps=["n_dot_l"]),
        dict(kind="material_missing", old="d * u_light_diffuse * u_material_diffuse",
             new="d * u_light_diffuse", steps=["diffuse"], variant=1),
    ],
))

# ------------------------------------------------------------------------------------------------------- spot_light

TEMPLATES.append(dict(
    family="spot_light",
    styles=["names:classic", "negated_light_for_surface_dir", "if_else_block", "step_for_cutoff", "accumulate:+="],
    text="""
#version 330 core
""" + SPOT_UNIFORMS + """
void main() {
    vec3 N = normalize(v_normal);
    vec3 L = normalize(u_light_position - v_position);
    float NdotL = max(dot(N, L), 0.0);

    // how far from the spot's axis are we?
    vec3 axis = normalize(u_spot_target - u_light_position);
    float cosAng = dot(axis, -L);

    float factor;
    if (u_smooth) {
        factor = clamp((cosAng - u_spot_arc) / (1.0 - u_spot_arc), 0.0, 1.0);
    } else {
        factor = step(u_spot_arc, cosAng);
    }

    vec3 col = u_ambient * u_diffuse_color;
    col += factor * NdotL * u_light_color * u_diffuse_color;
    frag_color = vec4(col, 1.0);
}
""",
    bugs=[
        dict(kind="step_args_swapped", old="factor = step(u_spot_arc, cosAng);", new="factor = step(cosAng, u_spot_arc);",
             steps=["spot_cutoff"], note="the cut-off compared the wrong way"),
        dict(kind="surface_dir_flipped", old="float cosAng = dot(axis, -L);", new="float cosAng = dot(axis, L);",
             steps=["dir_to_surface"], variant=1),
        dict(kind="ambient_left_out", old="vec3 col = u_ambient * u_diffuse_color;", new="vec3 col = vec3(0.0);",
             steps=["color"]),
    ],
))

TEMPLATES.append(dict(
    family="spot_light",
    styles=["struct_uniforms:SpotLight", "helper:coneFactor(SpotLight)", "prototype", "early_return_in_helper"],
    inputs={"u_light_position": "spot.position", "u_spot_target": "spot.target", "u_spot_arc": "spot.cosCutoff",
            "u_smooth": "spot.soft", "u_light_color": "spot.color", "u_ambient": "ambientLight",
            "u_diffuse_color": "albedo"},
    text="""
#version 330 core

struct SpotLight {
    vec3 position;
    vec3 target;
    float cosCutoff;
    bool soft;
    vec3 color;
};

in vec3 v_normal;
in vec3 v_position;

uniform SpotLight spot;
uniform vec3 ambientLight;
uniform vec3 albedo;

out vec4 frag_color;

float coneFactor(SpotLight s, vec3 p);

void main() {
    vec3 n = normalize(v_normal);
    vec3 l = normalize(spot.position - v_position);
    float lambert = max(dot(n, l), 0.0);

    vec3 colour = ambientLight * albedo
                + coneFactor(spot, v_position) * lambert * spot.color * albedo;
    frag_color = vec4(colour, 1.0);
}

float coneFactor(SpotLight s, vec3 p) {
    vec3 dir = normalize(s.target - s.position);
    vec3 ray = normalize(p - s.position);
    float c = dot(dir, ray);
    if (s.soft)
        return clamp((c - s.cosCutoff) / (1.0 - s.cosCutoff), 0.0, 1.0);
    return c < s.cosCutoff ? 0.0 : 1.0;
}
""",
    bugs=[
        dict(kind="spot_dir_flipped", old="normalize(s.target - s.position)", new="normalize(s.position - s.target)",
             steps=["spot_dir"]),
        dict(kind="cutoff_flipped", old="return c < s.cosCutoff ? 0.0 : 1.0;", new="return c < s.cosCutoff ? 1.0 : 0.0;",
             steps=["spot_cutoff"], variant=1),
        dict(kind="light_colour_missing", old="lambert * spot.color * albedo", new="lambert * albedo",
             steps=["diffuse"]),
    ],
))

TEMPLATES.append(dict(
    family="spot_light",
    styles=["names:german", "define_uniform", "const_local", "one_line_statements", "split_expression"],
    text="""
#version 330 core
#define KEGEL u_spot_arc
""" + SPOT_UNIFORMS + """
void main() {
    const float eins = 1.0;
    vec3 normale = normalize(v_normal); vec3 zumLicht = normalize(u_light_position - v_position);
    float lambert = max(dot(normale, zumLicht), 0.0);

    vec3 achse = normalize(u_spot_target - u_light_position);
    vec3 strahl = normalize(v_position - u_light_position);
    float winkel = dot(achse, strahl);

    float hart = winkel < KEGEL ? 0.0 : eins;
    float weich = clamp((winkel - KEGEL) / (eins - KEGEL), 0.0, eins);
    float kegel = u_smooth ? weich : hart;

    vec3 farbe = u_ambient * u_diffuse_color
               + kegel * lambert * u_light_color * u_diffuse_color;
    frag_color = vec4(farbe, 1.0);
}
""",
    bugs=[
        dict(kind="smooth_swapped", old="u_smooth ? weich : hart", new="u_smooth ? hart : weich",
             steps=["spot_factor"]),
        dict(kind="ramp_denominator_negative", old="(eins - KEGEL)", new="(KEGEL - eins)", steps=["spot_ramp"],
             variant=1),
        dict(kind="ambient_no_material", old="vec3 farbe = u_ambient * u_diffuse_color", new="vec3 farbe = u_ambient",
             steps=["ambient"]),
    ],
))

TEMPLATES.append(dict(
    family="spot_light",
    styles=["for_one_light", "vec4_position_swizzle", "names:learnopengl", "accumulate:+=", "declarations_in_loop"],
    text="""
#version 330 core
""" + SPOT_UNIFORMS + """
void main() {
    vec4 lightPos4 = vec4(u_light_position, 1.0);
    vec4 fragPos4 = vec4(v_position, 1.0);
    vec3 result = u_ambient * u_diffuse_color;

    for (int i = 0; i < 1; i++) {
        vec3 norm = normalize(v_normal);
        vec3 toLight = normalize(lightPos4.xyz - fragPos4.xyz);
        float diff = max(dot(norm, toLight), 0.0);

        vec3 spotDirection = normalize(u_spot_target - lightPos4.xyz);
        float theta = dot(spotDirection, normalize(fragPos4.xyz - lightPos4.xyz));
        float epsilon = 1.0 - u_spot_arc;
        float intensity = clamp((theta - u_spot_arc) / epsilon, 0.0, 1.0);
        float inside = theta < u_spot_arc ? 0.0 : 1.0;
        float spotEffect = u_smooth ? intensity : inside;

        result += spotEffect * diff * u_light_color * u_diffuse_color;
    }

    frag_color = vec4(result, 1.0);
}
""",
    bugs=[
        dict(kind="surface_dir_not_normalized", old="dot(spotDirection, normalize(fragPos4.xyz - lightPos4.xyz))",
             new="dot(spotDirection, fragPos4.xyz - lightPos4.xyz)", steps=["dir_to_surface"]),
        dict(kind="light_pos_as_dir", old="normalize(lightPos4.xyz - fragPos4.xyz)", new="normalize(lightPos4.xyz)",
             steps=["light_dir"], variant=1),
        dict(kind="cutoff_flipped", old="theta < u_spot_arc ? 0.0 : 1.0", new="theta > u_spot_arc ? 0.0 : 1.0",
             steps=["spot_cutoff"]),
    ],
))

TEMPLATES.append(dict(
    family="spot_light",
    styles=["names:french", "in_params", "helper_vec4", "helper:cone", "nested_ternary", "call_in_main"],
    text="""
#version 330 core
""" + SPOT_UNIFORMS + """
float cone(in vec3 axe, in vec3 rayon, in float seuil, in bool doux)
{
    float c = dot(axe, rayon);
    float rampe = (c - seuil) / (1.0 - seuil);
    return doux ? clamp(rampe, 0.0, 1.0) : (c < seuil ? 0.0 : 1.0);
}

vec4 eclairer(vec3 n, vec3 l, float f)
{
    float lambert = max(dot(n, l), 0.0);
    return vec4(u_ambient * u_diffuse_color + f * lambert * u_light_color * u_diffuse_color, 1.0);
}

void main()
{
    vec3 n = normalize(v_normal);
    vec3 versLumiere = normalize(u_light_position - v_position);
    vec3 axe = normalize(u_spot_target - u_light_position);
    vec3 rayon = normalize(v_position - u_light_position);
    frag_color = eclairer(n, versLumiere, cone(axe, rayon, u_spot_arc, u_smooth));
}
""",
    bugs=[
        dict(kind="missing_normalize", old="vec3 n = normalize(v_normal);", new="vec3 n = v_normal;",
             steps=["normal"]),
        dict(kind="spot_not_applied", old="eclairer(n, versLumiere, cone(axe, rayon, u_spot_arc, u_smooth))",
             new="eclairer(n, versLumiere, 1.0)", steps=["diffuse"], variant=1,
             note="the cone is computed but never used"),
        dict(kind="ramp_swapped", old="float rampe = (c - seuil) / (1.0 - seuil);",
             new="float rampe = (seuil - c) / (1.0 - seuil);", steps=["spot_ramp"]),
    ],
))

# --------------------------------------------------------------------------------------------------------- bump_map

TEMPLATES.append(dict(
    family="bump_map",
    styles=["expand_times2_minus1", "normalize_in_place", "if_no_braces", "accumulate:+=", "names:letters"],
    text="""
#version 330 core
""" + BUMP_UNIFORMS + """
void main() {
    // normal map: [0,1] -> [-1,1]
    vec3 n = texture(u_normal_map, v_uv).rgb * 2.0 - 1.0;
    n = normalize(n);

    vec3 l = normalize(v_light_dir);
    vec3 e = normalize(v_eye_dir);
    vec3 h = normalize(l + e);

    float diff = max(dot(n, l), 0.0);
    vec3 c = diff * v_color.rgb;
    if (diff > 0.0)
        c += pow(max(dot(n, h), 0.0), u_shininess) * u_specular_color;

    frag_color = vec4(c, v_color.a);
}
""",
    bugs=[
        dict(kind="no_expansion", old="texture(u_normal_map, v_uv).rgb * 2.0 - 1.0;", new="texture(u_normal_map, v_uv).rgb;",
             steps=["bump_normal"]),
        dict(kind="alpha_one", old="frag_color = vec4(c, v_color.a);", new="frag_color = vec4(c, 1.0);",
             steps=["frag_color"], variant=1),
        dict(kind="specular_vertex_colour", old="* u_specular_color;", new="* v_color.rgb;", steps=["color"]),
    ],
))

TEMPLATES.append(dict(
    family="bump_map",
    styles=["names:german", "struct_locals:Oberflaeche", "helper_returns_struct", "prototype", "inversesqrt",
            "helper:glanzlicht"],
    text="""
#version 330 core
""" + BUMP_UNIFORMS + """
struct Oberflaeche {
    vec3 normale;
    vec3 licht;
    vec3 auge;
};

Oberflaeche vorbereiten(vec2 uv);
float glanzlicht(Oberflaeche o, float exponent);

void main() {
    Oberflaeche o = vorbereiten(v_uv);
    float diffus = max(dot(o.licht, o.normale), 0.0);
    float glanz = diffus > 0.0 ? glanzlicht(o, u_shininess) : 0.0;
    vec3 farbe = diffus * v_color.rgb + glanz * u_specular_color;
    frag_color = vec4(farbe, v_color.a);
}

Oberflaeche vorbereiten(vec2 uv) {
    Oberflaeche o;
    vec3 t = texture(u_normal_map, uv).rgb;
    o.normale = normalize((t - 0.5) * 2.0);
    o.licht = v_light_dir * inversesqrt(dot(v_light_dir, v_light_dir));
    o.auge = normalize(v_eye_dir);
    return o;
}

float glanzlicht(Oberflaeche o, float exponent) {
    vec3 mitte = normalize(o.licht + o.auge);
    return pow(max(dot(o.normale, mitte), 0.0), exponent);
}
""",
    bugs=[
        dict(kind="half_l_minus_v", old="normalize(o.licht + o.auge)", new="normalize(o.licht - o.auge)",
             steps=["half_vec"]),
        dict(kind="missing_normalize", old="o.normale = normalize((t - 0.5) * 2.0);", new="o.normale = (t - 0.5) * 2.0;",
             steps=["normal"], variant=1),
        dict(kind="hardcoded_exponent", old="glanzlicht(o, u_shininess)", new="glanzlicht(o, 16.0)",
             steps=["spec_power"], note="the default shininess 16"),
    ],
))

TEMPLATES.append(dict(
    family="bump_map",
    styles=["names:french", "define_uniform", "vec4_colour", "step_guard", "one_line_statements", "alpha_written_apart"],
    text="""
#version 330 core
#define BRILLANCE u_shininess
""" + BUMP_UNIFORMS + """
void main() {
    vec4 echantillon = texture(u_normal_map, v_uv);
    vec3 n = normalize(2.0 * (echantillon.xyz - vec3(0.5)));

    vec3 l = normalize(v_light_dir); vec3 v = normalize(v_eye_dir); vec3 h = normalize(l + v);

    float lambert = max(dot(l, n), 0.0);
    float spec = pow(max(dot(n, h), 0.0), BRILLANCE) * step(0.0, dot(l, n));

    vec4 couleur = lambert * v_color + spec * vec4(u_specular_color, 0.0);
    couleur.a = v_color.a;
    frag_color = couleur;
}
""",
    bugs=[
        dict(kind="step_on_clamped", old="step(0.0, dot(l, n))", new="step(0.0, lambert)", steps=["spec_power"],
             note="step of the clamped cosine is always 1"),
        dict(kind="light_not_normalized", old="vec3 l = normalize(v_light_dir);", new="vec3 l = v_light_dir;",
             steps=["light_vec"], variant=1),
        dict(kind="alpha_times_lambert", old="couleur.a = v_color.a;", new="couleur.a = lambert * v_color.a;",
             steps=["frag_color"]),
    ],
))

TEMPLATES.append(dict(
    family="bump_map",
    styles=["for_one_light", "declarations_far", "expand_in_place", "inversesqrt_in_place", "if_block",
            "accumulate:+="],
    text="""
#version 330 core
""" + BUMP_UNIFORMS + """
void main() {
    vec3 tex, N, L, E, H;
    float d, s;

    tex = texture(u_normal_map, v_uv).rgb;
    N = tex - 0.5;
    N *= 2.0;
    N = normalize(N);
    E = normalize(v_eye_dir);

    vec3 result = vec3(0.0);
    for (int i = 0; i < 1; i++) {
        L = v_light_dir;
        L *= inversesqrt(dot(L, L));
        H = normalize(L + E);
        d = max(dot(L, N), 0.0);
        s = 0.0;
        if (d > 0.0) { s = pow(max(dot(N, H), 0.0), u_shininess); }
        result += d * v_color.rgb;
        result += s * u_specular_color;
    }
    frag_color = vec4(result, v_color.a);
}
""",
    bugs=[
        dict(kind="expansion_without_offset", old="N = tex - 0.5;", new="N = tex;", steps=["bump_normal"],
             note="times 2 without taking 0.5 off first"),
        dict(kind="eye_not_normalized_in_half", old="H = normalize(L + E);", new="H = normalize(L + v_eye_dir);",
             steps=["half_vec"], variant=1),
        dict(kind="min_for_max", old="d = max(dot(L, N), 0.0);", new="d = min(dot(L, N), 0.0);", steps=["diffuse"]),
    ],
))

TEMPLATES.append(dict(
    family="bump_map",
    styles=["names:wi_wo", "helper_inout", "in_params", "helper:unpackNormal", "vec4_from_components"],
    text="""
#version 330 core
""" + BUMP_UNIFORMS + """
vec3 unpackNormal(in vec3 rgb) { return (rgb - 0.5) * 2.0; }

void addSpecular(inout vec3 c, in vec3 n, in vec3 wh, in float nl)
{
    if (nl > 0.0) {
        c += pow(max(dot(n, wh), 0.0), u_shininess) * u_specular_color;
    }
}

void main()
{
    vec3 n = normalize(unpackNormal(texture(u_normal_map, v_uv).rgb));
    vec3 wi = normalize(v_light_dir);
    vec3 wo = normalize(v_eye_dir);
    float nl = max(dot(wi, n), 0.0);

    vec3 c = nl * v_color.rgb;
    addSpecular(c, n, normalize(wi + wo), nl);

    frag_color = vec4(c.r, c.g, c.b, v_color.a);
}
""",
    bugs=[
        dict(kind="flipped_view", old="vec3 wo = normalize(v_eye_dir);", new="vec3 wo = normalize(-v_eye_dir);",
             steps=["eye_vec"]),
        dict(kind="guard_bypassed", old="addSpecular(c, n, normalize(wi + wo), nl);",
             new="addSpecular(c, n, normalize(wi + wo), 1.0);", steps=["spec_power"], variant=1),
        dict(kind="diffuse_colour_missing", old="vec3 c = nl * v_color.rgb;", new="vec3 c = vec3(nl);",
             steps=["color"]),
    ],
))

# ------------------------------------------------------------------------------- more of each: mix, early returns

TEMPLATES.append(dict(
    family="blinn_phong",
    styles=["mix_guard", "max_zero_first", "early_return_raw_dot", "names:long", "swizzle_rgb", "const_global"],
    text="""
#version 330 core
""" + BLINN_UNIFORMS + """
const vec4 OPAQUE = vec4(0.0, 0.0, 0.0, 1.0);

void main()
{
    vec3 ambientTerm = u_ambient.rgb * u_diffuse_color.rgb;

    vec3 surfaceNormal = normalize(v_normal);
    vec3 lightDirection = normalize(u_light_position - v_position);
    float lambert = dot(surfaceNormal, lightDirection);
    if (lambert <= 0.0) {
        // light is behind the surface: only ambient
        frag_color = vec4(ambientTerm, 0.0) + OPAQUE;
        return;
    }

    vec3 viewDirection = normalize(u_eye_position - v_position);
    vec3 halfwayDirection = normalize(lightDirection + viewDirection);
    float specularAngle = max(0.0, dot(surfaceNormal, halfwayDirection));
    float specularStrength = mix(0.0, pow(specularAngle, u_shininess), float(lambert > 0.0));

    vec3 lighting = ambientTerm;
    lighting = lighting + lambert * u_light_color * u_diffuse_color;
    lighting = lighting + specularStrength * u_light_color * u_specular_color;
    frag_color = vec4(lighting, 1.0);
}
""",
    bugs=[
        dict(kind="view_from_origin", old="normalize(u_eye_position - v_position)", new="normalize(-v_position)",
             steps=["view_dir"], note="the eye taken at the origin"),
        dict(kind="specular_diffuse_too", old="specularStrength * u_light_color * u_specular_color",
             new="specularStrength * u_light_color * u_specular_color * u_diffuse_color", steps=["specular"],
             variant=1),
    ],
))

TEMPLATES.append(dict(
    family="spot_light",
    styles=["mix_for_ternary", "names:abbrev", "helper_vec4", "smooth_as_float", "comments"],
    text="""
#version 330 core
""" + SPOT_UNIFORMS + """
// returns the lit colour, alpha 1
vec4 spotLit(vec3 n, vec3 l, float k) {
    float nl = max(dot(n, l), 0.0);
    vec3 amb = u_ambient * u_diffuse_color;
    vec3 dif = k * nl * u_light_color * u_diffuse_color;
    return vec4(amb + dif, 1.0);
}

void main() {
    vec3 n = normalize(v_normal);
    vec3 l = normalize(u_light_position - v_position);

    vec3 sd = normalize(u_spot_target - u_light_position);      // spot direction
    vec3 ld = normalize(v_position - u_light_position);         // light -> point
    float cs = dot(sd, ld);

    float hard = cs < u_spot_arc ? 0.0 : 1.0;
    float soft = clamp((cs - u_spot_arc) / (1.0 - u_spot_arc), 0.0, 1.0);
    float k = mix(hard, soft, float(u_smooth));

    frag_color = spotLit(n, l, k);
}
""",
    bugs=[
        dict(kind="mix_weight_flipped", old="mix(hard, soft, float(u_smooth))", new="mix(soft, hard, float(u_smooth))",
             steps=["spot_factor"]),
        dict(kind="spot_on_ambient_too", old="return vec4(amb + dif, 1.0);", new="return vec4(k * (amb + dif), 1.0);",
             steps=["color"], variant=1, note="the cone darkens the ambient light too"),
    ],
))

TEMPLATES.append(dict(
    family="bump_map",
    styles=["early_return_raw_dot", "names:long", "swizzle_xyz", "expand_minus_vec3", "max_zero_first"],
    text="""
#version 330 core
""" + BUMP_UNIFORMS + """
void main()
{
    vec3 mapNormal = normalize(texture(u_normal_map, v_uv).xyz * 2.0 - vec3(1.0));
    vec3 lightDirection = normalize(v_light_dir);
    float lambert = dot(lightDirection, mapNormal);

    if (lambert <= 0.0) {
        frag_color = vec4(0.0, 0.0, 0.0, v_color.a);    // unlit
        return;
    }

    vec3 eyeDirection = normalize(v_eye_dir);
    vec3 halfway = normalize(lightDirection + eyeDirection);
    float highlight = pow(max(0.0, dot(mapNormal, halfway)), u_shininess);

    frag_color = vec4(lambert * v_color.xyz + highlight * u_specular_color, v_color.w);
}
""",
    bugs=[
        dict(kind="flipped_light", old="normalize(v_light_dir)", new="normalize(-v_light_dir)", steps=["light_vec"]),
        dict(kind="specular_diffuse_too", old="highlight * u_specular_color", new="highlight * u_specular_color * v_color.xyz",
             steps=["color"], variant=1),
    ],
))
