"""Compare how well the two PyPI tree-sitter GLSL grammars parse real-world GLSL.

Grammars measured: ``tree_sitter_glsl`` and ``tree_sitter_glsl_spec``.

For every shader in ``bench/grammar_corpus/`` (``*.frag`` / ``*.vert``, each one
compiles on a GL 4.5 core driver) the script reports, per grammar, whether the
parse tree's root ``has_error``, how many ERROR and MISSING nodes it contains
and on which source lines they start.  A summary gives the number of files each
grammar parses cleanly and the total number of error nodes.  Finally a list of
gap probes -- small snippets exercising one language feature each -- shows
which features each grammar accepts (pass = no ERROR or MISSING node).

Only syntax errors are measured: a snippet that parses without error but into
the wrong construct still counts as a pass.

Usage: python bench/grammars.py
"""

from __future__ import annotations

import importlib
import warnings
from dataclasses import dataclass, field
from pathlib import Path

import tree_sitter

GRAMMARS = ("tree_sitter_glsl", "tree_sitter_glsl_spec")
CORPUS_DIR = Path(__file__).resolve().parent / "grammar_corpus"
SHADER_SUFFIXES = (".frag", ".vert")


def in_main(body: str) -> str:
    """Wrap statements in a ``void main()`` so they can be probed in isolation."""
    return "void main() {\n" + body + "\n}\n"


# (name, snippet) pairs, each probing one construct; every snippet is valid GLSL.
PROBES: list[tuple[str, str]] = [
    # Preprocessor
    ("#version 330 core", "#version 330 core\nvoid main() {}\n"),
    ("#extension directive", "#extension GL_ARB_shader_image_load_store : enable\n"),
    ("#pragma directive", "#pragma optimize(off)\n"),
    ("#line directive", "#line 10 2\n"),
    ("#undef directive", "#define N 4\n#undef N\n"),
    ("#define object macro", "#define N 4\nfloat a[N];\n"),
    ("#define function macro", "#define SQ(x) ((x) * (x))\nfloat f(float v) { return SQ(v); }\n"),
    ("#define line continuation", "#define LERP(a, b, t) \\\n    mix((a), (b), (t))\n"),
    ("#ifdef around function",
     "#ifdef FOG\nfloat fog(float d) { return d; }\n"
     "#else\nfloat fog(float d) { return 0.0; }\n#endif\n"),
    ("#if expr around decl",
     "#if defined(A) && B > 1\nuniform float x;\n#elif B == 1\nuniform int x;\n#endif\n"),
    ("#ifdef inside function", in_main("float a = 1.0;\n#ifdef FOG\na *= 2.0;\n#endif\n")),
    ("#error directive", '#if 0\n#error "unsupported"\n#endif\n'),
    ("macro statement without ';'",
     "#define SWAP(a, b) { float t = a; a = b; b = t; }\n"
     + in_main("float x = 1.0, y = 2.0;\nSWAP(x, y)")),
    ("top-level macro invocation", "#define DECL(n) uniform float n;\nDECL(uA)\nvoid main() {}\n"),
    ("#ifdef splitting a brace",
     in_main("float a = 0.0;\n#ifdef X\nif (a > 0.0) {\n#else\nif (a < 0.0) {\n#endif\n"
             "    a = 1.0;\n}")),
    ("#ifdef inside call arguments",
     in_main("vec3 c = vec3(\n#ifdef X\n    1.0,\n#else\n    0.0,\n#endif\n    0.0, 0.0);")),
    # Qualifiers and global declarations
    ("precision statement", "precision highp float;\n"),
    ("precision qualifier on decl", "highp vec4 c;\nmediump float f;\n"),
    ("lowp sampler / sampler precision", "uniform lowp sampler2D t;\nprecision mediump sampler2D;\n"),
    ("layout(std140) uniform;", "layout(std140) uniform;\n"),
    ("layout(early_fragment_tests) in;", "layout(early_fragment_tests) in;\n"),
    ("layout(location=0) out", "layout(location = 0) out vec4 fragColor;\n"),
    ("layout(location=1) flat in", "layout(location = 1) flat in uint vId;\n"),
    ("layout(binding) uniform sampler", "layout(binding = 0) uniform sampler2D uTex;\n"),
    ("layout(location) uniform", "layout(location = 3) uniform float uScale;\n"),
    ("uniform with initializer", "uniform float uShininess = 32.0;\n"),
    ("flat/noperspective/centroid in",
     "flat in int a;\nnoperspective in vec2 b;\ncentroid in vec3 c;\nsmooth in vec4 d;\n"),
    ("qualifier order 'out flat'", "layout(location = 1) out flat int vLayer;\n"),
    ("legacy attribute/varying", "attribute vec3 aPos;\nvarying vec2 vUv;\n"),
    # Interface blocks and structs
    ("uniform block, named instance",
     "layout(std140, binding = 0) uniform Camera {\n    mat4 view;\n    vec4 pos;\n} camera;\n"),
    ("uniform block, anonymous",
     "layout(std140) uniform Lights {\n    vec4 color[8];\n    int count;\n};\n"),
    ("in/out interface block", "in VertexData {\n    vec2 uv;\n    mat3 tbn;\n} fs_in;\n"),
    ("out gl_PerVertex redeclaration", "out gl_PerVertex {\n    vec4 gl_Position;\n};\n"),
    ("buffer block (SSBO)", "layout(std430, binding = 0) buffer Particles {\n    vec4 pos[];\n};\n"),
    ("image uniform", "layout(rgba8, binding = 1) uniform writeonly image2D uOut;\n"),
    ("struct declaration", "struct Light {\n    vec3 position;\n    float radius[2];\n};\n"),
    ("struct-array uniform", "struct Light { vec3 p; };\nuniform Light uLights[4];\n"),
    ("struct constructor", "struct Hit { float d; int m; };\nHit f() { return Hit(1.0, 0); }\n"),
    # Functions
    ("function prototype", "float attenuate(float d, float r);\n"),
    ("in/out/inout parameters", "void f(in float a, out float b, inout vec3 c) { b = a; c *= a; }\n"),
    ("const in parameter", "float f(const in float a) { return a; }\n"),
    ("array parameter / return type", "float[3] f(float a[3]) { return a; }\n"),
    # Arrays
    ("type-side array float[3] a;", in_main("float[3] a;")),
    ("const global array", "const float w[3] = float[3](0.2, 0.3, 0.5);\n"),
    ("float[](...) unsized ctor", in_main("float a[2] = float[](1.0, 2.0);")),
    ("float[3](...) sized ctor", in_main("float a[3] = float[3](1.0, 2.0, 3.0);")),
    ("array-of-arrays ctor", in_main("int b[2][2] = int[2][2](int[2](0, 1), int[2](2, 3));")),
    ("array .length()", in_main("float a[3];\nint n = a.length();")),
    # Identifiers that are keywords only in later GLSL versions
    ("sample as declared name / operand", in_main("vec4 sample = vec4(1.0);\nvec4 c = sample * 2.0;")),
    ("sample at statement start", in_main("vec4 sample = vec4(1.0);\nsample.x += 1.0;")),
    ("buffer at statement start (330)", in_main("float buffer = 1.0;\nbuffer += 1.0;")),
    # Declarations and expressions
    ("multi-declaration", in_main("float a = 1.0, b;\nvec3 x, y = vec3(0.0);")),
    ("const local", in_main("const vec2 e = vec2(1e-3, 0.0);")),
    ("(float(x) + ...) paren. ctor", in_main("int k[2];\nfloat t = (float(k[0]) + 0.5) / 16.0;")),
    ("matrix ctor / indexing", in_main("mat3 m = mat3(1.0);\nvec3 c = m[2];\nfloat e = m[1][2];")),
    ("swizzle assignment", in_main("vec3 n = vec3(0.0);\nn.xy = n.zx * 2.0;")),
    ("uint literals and bit ops",
     in_main("uint x = 0xFFu, y = 3u;\nuint h = (x >> 3u) ^ ~y & 0xFFu | 1u;\nh <<= 2;")),
    ("float literal forms", in_main("float a = 1e-3, b = .5, c = 2., d = 1.0f;")),
    ("logical xor ^^", in_main("bool a = true ^^ false;")),
    ("ternary chain",
     in_main("int m = 1;\nvec3 c = m == 0 ? vec3(0.0) : m == 1 ? vec3(1.0) : vec3(0.5);")),
    ("texture lookups",
     "uniform sampler2D s;\n"
     + in_main("vec4 a = textureLod(s, vec2(0.5), 0.0) + texelFetch(s, ivec2(0), 0);")),
    ("legacy gl_FragColor/texture2D",
     "uniform sampler2D t;\nvarying vec2 uv;\n" + in_main("gl_FragColor = texture2D(t, uv);")),
    # Statements
    ("for with break/continue",
     in_main("for (int i = 0; i < 4; ++i) {\n    if (i == 1) continue;\n    if (i == 3) break;\n}")),
    ("while loop", in_main("int i = 0;\nwhile (i < 4) i++;")),
    ("do-while loop", in_main("int i = 0;\ndo { i++; } while (i < 4);")),
    ("switch statement",
     in_main("int m = 1;\nswitch (m) {\ncase 0:\n    break;\ncase 1:\ncase 2: {\n    m = 3;\n"
             "    break;\n}\ndefault:\n    break;\n}")),
    ("discard", in_main("if (gl_FragCoord.x < 0.5) discard;")),
]


@dataclass
class ParseReport:
    """Syntax-error statistics of one source parsed by one grammar."""

    has_error: bool
    errors: int = 0
    missing: int = 0
    lines: list[str] = field(default_factory=list)

    @property
    def clean(self) -> bool:
        """True when the tree contains no ERROR or MISSING node."""
        return not self.has_error and self.errors == 0 and self.missing == 0

    @property
    def bad_nodes(self) -> int:
        """Total number of ERROR and MISSING nodes."""
        return self.errors + self.missing


def load_parsers() -> dict[str, tree_sitter.Parser]:
    """Return a parser per grammar module name listed in GRAMMARS."""
    parsers = {}
    for name in GRAMMARS:
        module = importlib.import_module(name)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", DeprecationWarning)
            language = tree_sitter.Language(module.language())
        parsers[name] = tree_sitter.Parser(language)
    return parsers


def iter_nodes(root: tree_sitter.Node):
    """Yield every node of the tree below (and including) root, depth first."""
    stack = [root]
    while stack:
        node = stack.pop()
        yield node
        stack.extend(reversed(node.children))


def line_span(node: tree_sitter.Node) -> str:
    """Describe the 1-based source lines a node covers, e.g. '12' or '12-14'."""
    first, last = node.start_point[0] + 1, node.end_point[0] + 1
    return str(first) if first == last else f"{first}-{last}"


def analyse(parser: tree_sitter.Parser, source: bytes) -> ParseReport:
    """Parse source and collect its ERROR and MISSING nodes."""
    root = parser.parse(source).root_node
    report = ParseReport(has_error=root.has_error)
    for node in iter_nodes(root):
        if node.is_missing:
            report.missing += 1
            report.lines.append(line_span(node) + "(M)")
        elif node.is_error:
            report.errors += 1
            report.lines.append(line_span(node))
    return report


def corpus_files(corpus_dir: Path = CORPUS_DIR) -> list[Path]:
    """List the corpus shaders in name order."""
    return sorted(p for p in corpus_dir.iterdir() if p.suffix in SHADER_SUFFIXES)


def measure(
    parsers: dict[str, tree_sitter.Parser], sources: dict[str, bytes]
) -> dict[str, dict[str, ParseReport]]:
    """Analyse every named source with every parser: result[source][grammar]."""
    return {
        label: {name: analyse(parser, source) for name, parser in parsers.items()}
        for label, source in sources.items()
    }


def print_table(headers: list[str], rows: list[list[str]]) -> None:
    """Print rows as left-aligned columns under a header line."""
    widths = [max(len(str(cell)) for cell in column) for column in zip(headers, *rows)]
    for row in [headers, ["-" * w for w in widths], *rows]:
        print("  ".join(str(cell).ljust(w) for cell, w in zip(row, widths)).rstrip())


def short(name: str) -> str:
    """Column label for a grammar module name."""
    return name.removeprefix("tree_sitter_")


def print_corpus_table(results: dict[str, dict[str, ParseReport]]) -> None:
    """Per-file table: has_error, ERROR count, MISSING count and lines per grammar."""
    headers = ["file"]
    for name in GRAMMARS:
        headers += [f"{short(name)}:err", "ERROR", "MISS", "lines (M = MISSING)"]
    rows = []
    for label, reports in results.items():
        row = [label]
        for name in GRAMMARS:
            r = reports[name]
            lines = ",".join(r.lines) or "-"
            row += ["yes" if r.has_error else "no", str(r.errors), str(r.missing), lines]
        rows.append(row)
    print_table(headers, rows)


def clean_count(results: dict[str, dict[str, ParseReport]], grammar: str) -> str:
    """'clean/total' count of the sources the grammar parsed without error nodes."""
    return f"{sum(reports[grammar].clean for reports in results.values())}/{len(results)}"


def print_summary(results: dict[str, dict[str, ParseReport]]) -> None:
    """Files parsed cleanly and total error nodes per grammar."""
    rows = []
    for name in GRAMMARS:
        reports = [per_file[name] for per_file in results.values()]
        rows.append([
            name,
            clean_count(results, name),
            str(sum(r.errors for r in reports)),
            str(sum(r.missing for r in reports)),
            str(sum(r.bad_nodes for r in reports)),
        ])
    print_table(["grammar", "clean files", "ERROR", "MISSING", "total error nodes"], rows)


def print_probes(results: dict[str, dict[str, ParseReport]]) -> None:
    """Pass/fail per grammar for each gap probe, followed by pass counts."""
    rows = [
        [label] + ["pass" if reports[name].clean else "FAIL" for name in GRAMMARS]
        for label, reports in results.items()
    ]
    print_table(["probe"] + [short(name) for name in GRAMMARS], rows)
    totals = ", ".join(f"{short(name)} {clean_count(results, name)}" for name in GRAMMARS)
    print(f"probes passed: {totals}")


def main() -> None:
    """Run the corpus and probe measurements and print the report."""
    parsers = load_parsers()
    corpus = measure(parsers, {p.name: p.read_bytes() for p in corpus_files()})
    probes = measure(parsers, {label: snippet.encode() for label, snippet in PROBES})

    print(f"== Corpus: {len(corpus)} shaders in {CORPUS_DIR.name}/ ==")
    print_corpus_table(corpus)
    print("\n== Summary ==")
    print_summary(corpus)
    print("\n== Gap probes (pass = no ERROR/MISSING node) ==")
    print_probes(probes)


if __name__ == "__main__":
    main()
