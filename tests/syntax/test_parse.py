"""Tests for shaderdbg.parse: declarations, types, storage, scopes, assignment sites, statements, gaps."""

from __future__ import annotations

import pytest

from shaderdbg.syntax.tree import parse

DECLS = """\
#version 330 core
struct Light { vec3 color; float k[2]; };
struct Pair { vec3 a, b; mat3 m; };
uniform Light u_lights[3];
uniform struct Inline { float x; } u_inline;
uniform float u_w[4], u_one;
float[2] g_type_side;
float g_name_side[5];
float[2] g_t1, g_t2;
layout(location = 0) in vec3 v_n;
flat in int v_id;
layout(location = 0) out vec4 fragColor;
const float PI = 3.14159;
float g_plain;
void f(in float a, out vec2 b, inout int c, float d, const in float e, float arr[3]) {
    b = vec2(a);
    c += 1;
}
void main() {
    float a = 1.0, b;
    int c[3];
    fragColor = vec4(a);
}
"""

SCOPES = """\
#version 330 core
out vec4 o;
void main() {
    float x = 0.0;
    {
        float x = 2.0;
        x += 1.0;
    }
    for (int i = 0; i < 3; i++) {
        x += float(i);
    }
    o = vec4(x);
}
"""

ASSIGN = """\
#version 330 core
out vec4 o;
void split(float v, out float whole, inout float acc) { whole = v; acc += v; }
void main() {
    float a = 1.0;
    float b;
    b = 2.0;
    b += a;
    int n = 0;
    n++;
    --n;
    float w;
    float acc = 0.0;
    split(a, w, acc);
    float ip;
    float fr = modf(a, ip);
    vec3 v;
    v.x = 1.0;
    float arr[2];
    arr[1] = 3.0;
    if (a > 0.0) b = 5.0;
    for (int i = 0; i < 3; i++) {
        acc += 1.0;
    }
    o = vec4(a, b, fr, acc);
}
"""


def line_of(source: str, snippet: str) -> int:
    """The 1-based number of the one line of `source` containing `snippet`."""
    hits = [i for i, text in enumerate(source.splitlines(), 1) if snippet in text]
    assert len(hits) == 1, f"{snippet!r} is on lines {hits}"
    return hits[0]


def one(info, name, function="any"):
    found = [v for v in info.named(name) if function == "any" or v.function == function]
    assert len(found) == 1, f"{name} declared {len(found)} times"
    return found[0]


def sites(var):
    return sorted((s.kind, s.line) for s in var.assignments)


# -- declarations ---------------------------------------------------------------------------

@pytest.mark.parametrize("name, function, type_, array", [
    ("u_lights", None, "Light", ("3",)),          # struct-array uniform
    ("u_inline", None, "Inline", ()),             # struct defined in the declaration
    ("u_w", None, "float", ("4",)),
    ("u_one", None, "float", ()),                 # second name of a multi-declaration
    ("g_type_side", None, "float", ("2",)),       # array on the type side
    ("g_name_side", None, "float", ("5",)),       # array on the name side
    ("g_t1", None, "float", ("2",)),
    ("g_t2", None, "float", ("2",)),              # type-side array applies to every name
    ("v_n", None, "vec3", ()),
    ("v_id", None, "int", ()),
    ("PI", None, "float", ()),
    ("a", "main", "float", ()),                   # `float a = 1.0, b;`
    ("b", "main", "float", ()),
    ("c", "main", "int", ("3",)),
    ("b", "f", "vec2", ()),
    ("arr", "f", "float", ("3",)),                # array parameter
])
def test_declared_types(name, function, type_, array):
    """Each declaration yields its base type and array dimensions, type side or name side."""
    var = one(parse(DECLS), name, function)
    assert (var.type, var.array) == (type_, array)


def test_full_type_spells_the_array():
    """full_type joins the base type and its dimensions as GLSL writes them."""
    info = parse(DECLS)
    assert one(info, "u_lights").full_type == "Light[3]"
    assert one(info, "v_n").full_type == "vec3"


def test_array_of_arrays_type_side_is_inner_dimension():
    """`float[2] g[3]` is GLSL's float[3][2]: the name-side size is the outer one (GLSL 4.60 §4.1.9)."""
    info = parse("#version 430\nfloat[2] g[3];\nvoid main() {}\n")
    assert one(info, "g").array == ("3", "2")


def test_struct_definitions_list_fields_in_order():
    """Struct fields keep order, multi-name fields split, and field arrays are recorded."""
    structs = parse(DECLS).structs
    assert structs["Light"] == [("color", "vec3", ()), ("k", "float", ("2",))]
    assert structs["Pair"] == [("a", "vec3", ()), ("b", "vec3", ()), ("m", "mat3", ())]
    assert structs["Inline"] == [("x", "float", ())]


@pytest.mark.parametrize("name, function, storage", [
    ("u_lights", None, "uniform"),
    ("u_one", None, "uniform"),
    ("v_n", None, "in"),
    ("v_id", None, "in"),               # `flat in`
    ("fragColor", None, "out"),         # `layout(...) out`
    ("PI", None, "const"),
    ("g_plain", None, "global"),
    ("g_type_side", None, "global"),
    ("a", "main", "local"),
    ("a", "f", "param"),
])
def test_storage_kinds(name, function, storage):
    """Qualifiers map to one storage word; layout and interpolation qualifiers don't confuse it."""
    assert one(parse(DECLS), name, function).storage == storage


@pytest.mark.parametrize("name, mode", [("a", "in"), ("b", "out"), ("c", "inout"), ("d", "in"), ("e", "in")])
def test_parameter_modes(name, mode):
    """Parameters are in (explicit, implicit or const in), out or inout."""
    var = one(parse(DECLS), name, "f")
    assert var.param_mode == mode
    assert var.function == "f"


def test_legacy_storage_words_are_inputs():
    """`varying` and `attribute` declare inputs of a fragment shader."""
    info = parse("#version 120\nvarying vec3 v_old;\nvoid main() {}\n")
    assert one(info, "v_old").storage == "in"


def test_qualifier_text_is_kept_whole():
    """The full qualifier text survives, so instrument can strip exactly it."""
    info = parse(DECLS)
    assert one(info, "v_n").qualifier == "layout(location = 0) in"
    assert one(info, "v_id").qualifier == "flat in"
    assert one(info, "g_plain").qualifier == ""


def test_declaration_lines():
    """Each variable records the line it is declared on."""
    info = parse(DECLS)
    assert one(info, "v_id").line == line_of(DECLS, "flat in int v_id")
    assert one(info, "b", "main").line == line_of(DECLS, "float a = 1.0, b;")


def test_functions_are_listed_with_params():
    """Functions carry their name, return type, line and parameters in order."""
    info = parse(DECLS)
    assert [f.name for f in info.functions] == ["f", "main"]
    f = info.function("f")
    assert f.return_type == "void"
    assert [p.name for p in f.params] == ["a", "b", "c", "d", "e", "arr"]
    assert f.line == line_of(DECLS, "void f(")
    assert info.function("nope") is None


# -- scopes ---------------------------------------------------------------------------------

def offset_of(source: str, snippet: str) -> int:
    assert source.count(snippet) == 1, snippet
    return source.encode().index(snippet.encode())


def test_shadowing_resolves_to_inner_declaration():
    """Inside a nested block the inner `x` wins; after the block the outer one is back."""
    info = parse(SCOPES)
    inner = info.visible("x", offset_of(SCOPES, "x += 1.0"))
    outer = info.visible("x", offset_of(SCOPES, "o = vec4(x)"))
    assert inner.line == line_of(SCOPES, "float x = 2.0")
    assert outer.line == line_of(SCOPES, "float x = 0.0")


def test_for_loop_variable_is_scoped_to_the_loop():
    """A for-header variable is visible in the body and not after the loop."""
    info = parse(SCOPES)
    assert info.visible("i", offset_of(SCOPES, "x += float(i)")).name == "i"
    assert info.visible("i", offset_of(SCOPES, "o = vec4(x)")) is None


def test_local_is_not_visible_before_its_declaration():
    """A local's scope starts after its declarator, not at the top of the block."""
    info = parse(SCOPES)
    assert info.visible("i", offset_of(SCOPES, "float x = 0.0")) is None
    assert info.visible("x", offset_of(SCOPES, "float x = 0.0")) is None


def test_parameters_are_visible_in_their_body_only():
    """A parameter resolves inside its function's body, never in another function."""
    info = parse(DECLS)
    assert info.visible("d", offset_of(DECLS, "c += 1")).function == "f"
    assert info.visible("d", offset_of(DECLS, "fragColor = vec4(a)")) is None


def test_globals_visible_after_declaration():
    """A global is visible from its declaration on, in every function."""
    info = parse(DECLS)
    assert info.visible("g_plain", offset_of(DECLS, "fragColor = vec4(a)")).storage == "global"
    assert info.visible("g_plain", offset_of(DECLS, "const float PI")) is None


# -- assignment sites -----------------------------------------------------------------------

@pytest.mark.parametrize("name, expected", [
    ("a", [("after", "float a = 1.0;")]),                                   # initializer
    ("b", [("after", "b = 2.0;"), ("after", "b += a;"), ("wrap", "if (a > 0.0) b = 5.0;")]),
    ("n", [("after", "int n = 0;"), ("after", "n++;"), ("after", "--n;")]),
    ("w", [("after", "split(a, w, acc);")]),                                # out argument
    ("acc", [("after", "float acc = 0.0;"), ("after", "split(a, w, acc);"),  # inout argument
             ("after", "acc += 1.0;")]),
    ("ip", [("after", "float fr = modf(a, ip);")]),                         # built-in out argument
    ("fr", [("after", "float fr = modf(a, ip);")]),
    ("v", [("after", "v.x = 1.0;")]),                                       # swizzle target
    ("arr", [("after", "arr[1] = 3.0;")]),                                  # element target
    ("i", [("body", "for (int i = 0; i < 3; i++) {")]),                     # for header -> body
])
def test_assignment_sites(name, expected):
    """=, op=, ++/--, initializers, out/inout arguments and element writes are all assignments."""
    var = one(parse(ASSIGN), name, "main")
    assert sites(var) == sorted((kind, line_of(ASSIGN, snippet)) for kind, snippet in expected)


def test_uninitialised_declaration_is_not_an_assignment():
    """`float b;` and the uninitialised name of `float a = 1.0, b;` record no site."""
    assert one(parse(DECLS), "b", "main").assignments == []
    assert ("after", line_of(ASSIGN, "float b;")) not in sites(one(parse(ASSIGN), "b", "main"))


def test_for_header_site_is_the_loop_body():
    """The for-header's `int i = 0` and `i++` capture at the start of the body block."""
    info = parse(ASSIGN)
    (site,) = one(info, "i", "main").assignments
    body = info.source.encode()[site.start:site.end].decode()
    assert body.startswith("{") and "acc += 1.0;" in body and body.rstrip().endswith("}")


def test_site_spans_its_statement():
    """An "after" site's byte range is exactly its statement, and a "wrap" site's its lone body."""
    info = parse(ASSIGN)
    data = info.source.encode()
    spans = {s.kind: data[s.start:s.end].decode() for s in one(info, "b", "main").assignments}
    assert spans["after"] in ("b = 2.0;", "b += a;")
    assert spans["wrap"] == "b = 5.0;"


def test_param_sites_in_and_inout_at_body_start():
    """in and inout parameters get a body-start site; an out parameter only its assignments."""
    info = parse(DECLS)
    f = info.function("f")
    line = line_of(DECLS, "void f(")
    assert ("body", line) in sites(one(info, "a", "f"))
    assert ("body", line) in sites(one(info, "c", "f"))
    assert sites(one(info, "b", "f")) == [("after", line_of(DECLS, "b = vec2(a);"))]
    body = [s for s in one(info, "a", "f").assignments if s.kind == "body"][0]
    assert (body.start, body.end) == f.body


def test_assignment_goes_to_the_shadowing_variable():
    """`x += 1.0` in the inner block is a site of the inner x, not of the outer one."""
    info = parse(SCOPES)
    inner, outer = sorted(info.named("x"), key=lambda v: -v.line)
    add = line_of(SCOPES, "x += 1.0")
    assert ("after", add) in sites(inner)
    assert ("after", add) not in sites(outer)
    assert ("after", line_of(SCOPES, "x += float(i)")) in sites(outer)


def test_global_assigned_in_a_function():
    """A write to a global inside a function is a site of the global."""
    src = "#version 330\nfloat g;\nvoid main() {\n    g = 1.0;\n}\n"
    assert sites(one(parse(src), "g")) == [("after", 4)]


# -- statements -----------------------------------------------------------------------------

def test_statements_on_outermost_first():
    """A loop and its lone body on one line come back loop first."""
    src = "#version 330\nvoid main() {\n    float y = 0.0;\n    for (int i = 0; i < 3; i++) y += 1.0;\n}\n"
    found = parse(src).statements_on(4)
    assert [s.type for s in found] == ["for_statement", "expression_statement"]
    assert [s.in_list for s in found] == [True, False]


def test_statements_on_a_function_closing_brace_is_empty():
    """A line holding only a function's `}` (or nothing) has no statement."""
    info = parse(SCOPES)
    assert info.statements_on(len(SCOPES.splitlines())) == []
    assert info.statements_on(line_of(SCOPES, "void main")) == []


def test_statements_on_a_block_closing_brace_gives_the_statement_it_ends():
    """A `}` closing an if/for block stands for the statement that ends there (documented fallback)."""
    info = parse(SCOPES)
    close = line_of(SCOPES, "x += float(i)") + 1
    assert [s.type for s in info.statements_on(close)][0] == "for_statement"


def test_for_header_parts_are_not_statements():
    """The init of a for header is not a statement of its own."""
    info = parse(SCOPES)
    line = line_of(SCOPES, "for (int i")
    assert [s.type for s in info.statements_on(line)] == ["for_statement", "compound_statement"]


def test_statements_record_function_and_extent():
    """Statements know their function and their first and last line."""
    info = parse(SCOPES)
    (block,) = [s for s in info.statements_on(line_of(SCOPES, "    {")) if s.type == "compound_statement"]
    assert (block.line, block.end_line, block.function) == (5, 8, "main")


def test_discards_are_recorded_with_their_function():
    """Every `discard` is listed with its byte range and function."""
    src = ("#version 330\nvoid f() { discard; }\nvoid main() {\n    if (true) discard;\n}\n")
    info = parse(src)
    data = src.encode()
    assert [(data[s:e], fn) for s, e, fn in info.discards] == [(b"discard;", "f"), (b"discard;", "main")]


# -- parse gaps and version -----------------------------------------------------------------

GAP = """\
#version 330 core
out vec4 o;
void main() {
    vec4 pervertexEXT;
    pervertexEXT = vec4(0.0);
    float y = 1.0;
    y *= 2.0;
    o = vec4(y);
}
"""


def test_parse_gap_is_recorded_not_raised():
    """The grammar misreads `pervertexEXT = ...` (a mesh-shader qualifier to it) at statement start: an
    error entry on that line."""
    info = parse(GAP)
    assert info.errors
    assert {line for line, _ in info.errors} == {line_of(GAP, "pervertexEXT = vec4")}


def test_rest_parses_after_a_gap():
    """Declarations, sites and statements after the gap are all still found."""
    info = parse(GAP)
    y = one(info, "y", "main")
    assert sites(y) == [("after", line_of(GAP, "float y = 1.0")), ("after", line_of(GAP, "y *= 2.0"))]
    assert sites(one(info, "o")) == [("after", line_of(GAP, "o = vec4(y)"))]
    assert [s.type for s in info.statements_on(line_of(GAP, "y *= 2.0"))] == ["expression_statement"]


def test_clean_source_has_no_errors():
    """A well-formed shader records no parse gaps."""
    assert parse(DECLS).errors == []


@pytest.mark.parametrize("source, version, profile", [
    ("#version 330 core\nvoid main() {}\n", 330, "core"),
    ("#version 450\nvoid main() {}\n", 450, ""),
    ("// header\n  #  version 300 es\nvoid main() {}\n", 300, "es"),
    ("#version 120\nvoid main() {}\n", 120, ""),
    ("void main() {}\n", None, ""),
])
def test_version_detection(source, version, profile):
    """The #version number and profile are read wherever the directive sits."""
    info = parse(source)
    assert (info.version, info.version_profile) == (version, profile)


def test_first_declaration_skips_directives_and_comments():
    """first_declaration points at the first user declaration, past #version and comments."""
    src = "#version 330 core\n// note\nuniform float u;\nvoid main() {}\n"
    info = parse(src)
    assert src.encode()[info.first_declaration:].startswith(b"uniform float u;")
