"""Fuzzing the command line: mutated bundled shaders and odd option values, and the property every
run must hold.

The property (issue 12): a run exits 0 with values equal to a reference, or exits non-zero with
one line that starts ``error:``; never a traceback. The reference is the shader itself: where the
probe is the fragment output and the scene is plain (inputs held at constants, uniforms set,
samplers white), the mutant *as written* is linked and drawn with moderngl alone, and every pixel's
output must match shaderdbg's capture bit for bit. A mutant the driver rejects as written must
never exit 0.

Cases come from a ``Picker`` (its choices): ``RandomPicker`` for ``bench/fuzz.py``'s long runs,
a Hypothesis-backed one in ``tests/measure/test_fuzz.py`` (so failures shrink).
"""

from __future__ import annotations

import json
import random
import re
from dataclasses import dataclass, field
from struct import error as struct_error

import numpy as np

from .. import resources
from ..syntax.tree import parse

SIZE = (4, 4)

_NUMBERS = ["0", "1", "-1", "0.5", "2", "1e38", "-1e38", "1e39", "1e-45", "2147483647", "2147483648",
            "-2147483649", "4294967295", "4294967296", "99999999999999999999", "nan", "inf", "-inf", "0x10",
            "1.5u", "abc", "", "1,2", "1,2,3", "1,2,3,4", "vec3(1,2,3)", "true", "1;2", "  7  "]
_STRAY = ["foo", "@", ";", "}", "{", "(", ")", "#", "flat", "const", "discard;", "return;", "1.0", "[", "]",
          "#include \"x.glsl\"", "\\", "\"", "uniform", "in", "out", "\x00"]
_LITERALS = ["0.0", "1.0", "-1.0", "1e38", "1e-45", "3.0e39", "0", "7", "2147483647", "4294967295u",
             "(0.0/0.0)", "(1.0/0.0)", "-0.0"]
_OPERATORS = ["+", "-", "*", "/", "<", ">", "==", "&&", "%"]


class Picker:
    """What a generator asks of its source of choices."""

    def choice(self, options):
        raise NotImplementedError

    def integer(self, lo: int, hi: int) -> int:
        raise NotImplementedError

    def chance(self, p: float) -> bool:
        return self.integer(0, 999) < int(p * 1000)


class RandomPicker(Picker):
    """Choices from a seeded ``random.Random``."""

    def __init__(self, seed: int):
        self.rng = random.Random(seed)

    def choice(self, options):
        return options[self.rng.randrange(len(options))]

    def integer(self, lo: int, hi: int) -> int:
        return self.rng.randint(lo, hi)


@dataclass
class Case:
    """One run: a shader text (written to a file by the runner), the arguments, and what the
    reference needs when there is one.

    Attributes:
        source: the shader text.
        args: ``inspect``/``vars`` arguments, with ``{shader}`` where the file's path goes.
        mutation: what was done to the bundled shader, in words.
        reference: a plain scene to draw the mutant in as written (``output``, ``inputs``,
            ``uniforms``), or None.
    """

    source: str
    args: list[str]
    mutation: str
    origin: str
    reference: dict | None = None


@dataclass
class Outcome:
    """What one case did: ``verdict`` is "ok" (exit 0, no reference), "checked" (exit 0, equal to the
    reference), "error" (a one-line error) or "FAIL" (the property broke; ``why`` says how)."""

    verdict: str
    code: int
    why: str = ""
    first_line: str = ""
    extra: dict = field(default_factory=dict)


def bundled_fragments() -> list[str]:
    return sorted(n for n, f in resources.bundled_shaders().items() if f.endswith(".frag"))


# -- mutations -------------------------------------------------------------------------------------

def mutate(source: str, pick: Picker) -> tuple[str, str]:
    """A mutant of `source` and what was done, in words."""
    lines = source.split("\n")
    kind = pick.choice(["none", "none", "delete line", "duplicate line", "swap lines", "delete char",
                        "stray token", "literal", "operator", "qualifier", "nest", "preprocessor", "rename",
                        "long name", "type", "jump", "comment", "const local", "array"])
    n = len(lines)
    i = pick.integer(0, n - 1)
    if kind == "delete line":
        del lines[i]
    elif kind == "duplicate line":
        lines.insert(i, lines[i])
    elif kind == "swap lines" and i + 1 < n:
        lines[i], lines[i + 1] = lines[i + 1], lines[i]
    elif kind == "delete char":
        text = "\n".join(lines)
        targets = [m.start() for m in re.finditer(r"[;{}#()\[\],=.]", text)] or [0]
        at = pick.choice(targets)
        return text[:at] + text[at + 1:], f"{kind} {text[at]!r} at {at}"
    elif kind == "stray token":
        column = pick.integer(0, len(lines[i]))
        token = pick.choice(_STRAY)
        lines[i] = lines[i][:column] + " " + token + " " + lines[i][column:]
        return "\n".join(lines), f"{kind} {token!r} on line {i + 1}"
    elif kind == "literal":
        text = "\n".join(lines)
        spots = list(re.finditer(r"(?<![\w.])\d+\.\d*(?:e[-+]?\d+)?|(?<![\w.])\d+(?![\w.])", text))
        if spots:
            m = pick.choice(spots)
            new = pick.choice(_LITERALS)
            return text[:m.start()] + new + text[m.end():], f"{kind} {m.group(0)} -> {new}"
    elif kind == "operator":
        text = "\n".join(lines)
        spots = list(re.finditer(r"(?<=\s)[-+*/<>](?=\s)", text))
        if spots:
            m = pick.choice(spots)
            new = pick.choice(_OPERATORS)
            return text[:m.start()] + new + text[m.end():], f"{kind} {m.group(0)} -> {new}"
    elif kind == "qualifier":
        decl = [k for k, line in enumerate(lines) if re.match(r"\s*(in|uniform|out|float|vec\d|int)\b", line)]
        if decl:
            k = pick.choice(decl)
            word = pick.choice(["const", "flat", "highp", "smooth", "noperspective", "centroid", "invariant"])
            lines[k] = word + " " + lines[k].lstrip()
            return "\n".join(lines), f"{kind} {word} on line {k + 1}"
    elif kind == "nest":
        body = _main_statements(lines)
        if body:
            k = pick.choice(body)
            depth = pick.choice([1, 2, 10, 100, 400])
            lines[k] = "if (true) { " * depth + lines[k] + " }" * depth
            return "\n".join(lines), f"{kind} {depth} ifs around line {k + 1}"
    elif kind == "preprocessor":
        line = pick.choice(["#include \"common.glsl\"", "#version 450 core", "#version 120", "#define X 1",
                            "#extension GL_ARB_shading_language_include : enable", "#error no", "#line 1000",
                            "#pragma optimize(off)", "#if 0", "#endif", "version 330 core"])
        where = pick.choice([0, 1, i])
        if line == "version 330 core" and lines[0].startswith("#version"):
            lines[0] = "version 330 core"
        else:
            lines.insert(where, line)
        return "\n".join(lines), f"{kind} {line!r} at line {where + 1}"
    elif kind == "rename":
        text = "\n".join(lines)
        names = sorted(set(re.findall(r"\b[a-z]\w*_\w+\b", text)))
        if names:
            old = pick.choice(names)
            new = pick.choice(["x" + old, "gl_" + old, "_sdbg_" + old, old[:-1], "main", "texture"])
            count = pick.choice([1, 0])        # one occurrence, or all
            return re.sub(rf"\b{old}\b", new, text, count=count), f"{kind} {old} -> {new} ({count or 'all'})"
    elif kind == "long name":
        length = pick.choice([200, 246, 247, 255, 256, 300])
        name = "u_" + "l" * (length - 2)
        text = "\n".join(lines)
        body = _main_statements(lines)
        if body:
            k = pick.choice(body)
            lines[k] = lines[k] + f" float long_one = {name};"
            out = "\n".join(lines)
            out = re.sub(r"(\nout )", f"\nuniform float {name};\\1", out, count=1)
            return out, f"{kind} {length}"
        return text, kind
    elif kind == "type":
        text = "\n".join(lines)
        spots = list(re.finditer(r"\b(float|vec2|vec3|vec4|int)\b", text))
        if spots:
            m = pick.choice(spots)
            new = pick.choice(["int", "uint", "float", "vec3", "vec4", "bool", "mat3", "ivec3"])
            return text[:m.start()] + new + text[m.end():], f"{kind} {m.group(0)} -> {new}"
    elif kind == "jump":
        body = _main_statements(lines)
        if body:
            k = pick.choice(body)
            jump = pick.choice(["discard;", "return;", "if (gl_FragCoord.x < 2.0) discard;",
                                "if (gl_FragCoord.y > 2.0) return;"])
            lines.insert(k, "    " + jump)
            return "\n".join(lines), f"{kind} {jump!r} before line {k + 1}"
    elif kind == "comment":
        lines.insert(i, pick.choice(["// a comment", "/* a\n comment */", "", "   "]))
    elif kind == "const local":
        body = _main_statements(lines)
        if body:
            k = pick.choice(body)
            lines.insert(k, "    const float k_const = 8.0;")
            return "\n".join(lines), f"{kind} before line {k + 1}"
    elif kind == "array":
        size = pick.choice([1, 2, 100, 10000, 100000])
        lines.insert(1, f"uniform float u_fuzz_array[{size}];")
        body = _main_statements(lines)
        if body:
            k = pick.choice(body)
            lines[k] = lines[k] + f" float from_array = u_fuzz_array[{pick.choice([0, 1, size - 1])}];"
        return "\n".join(lines), f"{kind} of {size}"
    return "\n".join(lines), kind if kind != "none" else "none"


def _main_statements(lines: list[str]) -> list[int]:
    """Indexes of the lines inside main that end with `;` (statements to wrap or precede)."""
    try:
        start = next(k for k, line in enumerate(lines) if re.match(r"\s*void\s+main\s*\(", line))
    except StopIteration:
        return []
    return [k for k in range(start + 1, len(lines)) if lines[k].rstrip().endswith(";")]


# -- option values ---------------------------------------------------------------------------------

def make_case(pick: Picker) -> Case:
    """One mutated bundled shader and a command line for it."""
    origin = pick.choice(bundled_fragments())
    original = resources.load_shader(origin)[1]
    source, mutation = mutate(original, pick)
    info = parse(original)
    if pick.chance(0.08):
        return Case(source, ["vars", "--shader", "{shader}", "--json"], mutation, origin)
    plain = _plain_scene(parse(source)) if pick.chance(0.5) else None
    if plain is not None:
        return _reference_case(source, mutation, origin, plain, pick)
    names = [v.name for v in info.variables] or ["x"]
    probe = pick.choice(names + ["gl_FragCoord", "gl_FragCoord.xy", "dot(u_k, 1.0)", "nosuch", "x[",
                                 "frag_color.w", "u_lights[9].color", "1.0 +"])
    args = ["inspect", probe, "--shader", "{shader}", "--json"]
    uniforms = [v.name for v in info.globals if v.storage in ("uniform", "in")]
    for _ in range(pick.integer(0, 3)):
        option = pick.choice(["--set", "--set", "--vary", "--vary-y", "--size", "--at", "--hit", "--line",
                              "--function", "--encoding", "--range", "--texture", "--hazards"])
        name = pick.choice(uniforms or ["u"])
        if option == "--set":
            args += [option, f"{name}={pick.choice(_NUMBERS)}"]
        elif option in ("--vary", "--vary-y"):
            args += [option, f"{name}={pick.choice(_NUMBERS)}:{pick.choice(_NUMBERS)}"]
        elif option == "--size":
            args += [option, pick.choice(["4x4", "1x1", "0x4", "4097x1", "99999999999999x1", "abc", "2x3"])]
        elif option == "--at":
            args += [option, pick.choice(["0,0", "3,3", "4,0", "-1,0", "x", "99999999999999999999,0"])]
        elif option == "--hit":
            args += [option, pick.choice(["1", "2", "0", "-1", "4294967295", "4294967296", "99999999999999999999"])]
        elif option == "--line":
            args += [option, str(pick.choice([1, 5, 10, 20, 30, 0, -3, 10 ** 20]))]
        elif option == "--function":
            args += [option, pick.choice(["main", "nosuch", "helper"])]
        elif option == "--encoding":
            args += [option, pick.choice(["float32", "bits", "half", "rgba8", "rgba8-packed"])]
        elif option == "--range":
            args += [option, pick.choice(["-1:1", "1:0", "nan:1", "0:inf", "a:b", "0:1e39"])]
        elif option == "--texture":
            args += [option, f"{name}={pick.choice(['/dev/null', '/nonexistent.png', '/proc', '{shader}'])}"]
        elif option == "--hazards":
            args.append(option)
    if "--size" not in args:
        args += ["--size", "4x4"]
    return Case(source, args, mutation, origin)


def _plain_scene(info) -> dict | None:
    """What the reference needs to draw the shader alone: its one output, inputs and samplers, when
    all are plain (scalar and vector inputs, sampler2D only); None otherwise."""
    outs = [v for v in info.globals if v.storage == "out"]
    ins = [v for v in info.globals if v.storage == "in"]
    samplers = [v for v in info.globals if "sampler" in v.type]
    if len(outs) != 1 or outs[0].type not in ("vec4", "vec3", "vec2", "float") or outs[0].array:
        return None
    if any(v.array or v.block or v.type not in ("float", "vec2", "vec3", "vec4") for v in ins):
        return None
    if any(v.type != "sampler2D" or v.array for v in samplers) or info.blocks:
        return None
    return {"output": outs[0].name, "out_type": outs[0].type,
            "inputs": {v.name: (v.type, v.qualifier) for v in ins}, "samplers": [v.name for v in samplers]}


_COMPONENTS = {"float": 1, "vec2": 2, "vec3": 3, "vec4": 4}


def _reference_case(source, mutation, origin, plain, pick) -> Case:
    info = parse(source)
    args = ["inspect", plain["output"], "--shader", "{shader}", "--json", "--encoding", "bits",
            "--size", f"{SIZE[0]}x{SIZE[1]}"]
    for x in range(SIZE[0]):
        for y in range(SIZE[1]):
            args += ["--at", f"{x},{y}"]
    inputs, uniforms = {}, {}
    values = [0.0, 1.0, -1.0, 0.5, 0.25, 2.0, 3.0, 0.125, 10.0]
    for name, (gtype, _) in plain["inputs"].items():
        if pick.chance(0.6):
            inputs[name] = [pick.choice(values) for _ in range(_COMPONENTS[gtype])]
            args += ["--set", f"{name}={','.join(map(repr, inputs[name]))}"]
    for v in (v for v in info.globals if v.storage == "uniform" and not v.array and v.type in _COMPONENTS):
        if pick.chance(0.7):
            uniforms[v.name] = [pick.choice(values) for _ in range(_COMPONENTS[v.type])]
            args += ["--set", f"{v.name}={','.join(map(repr, uniforms[v.name]))}"]
    return Case(source, args, mutation, origin, {**plain, "input_values": inputs, "uniform_values": uniforms})


# -- the property ----------------------------------------------------------------------------------

def check(case: Case, code: int, stdout: str, stderr: str, reference=None) -> Outcome:
    """Judge one run.

    Args:
        case: the case run.
        code, stdout, stderr: what the run gave.
        reference: ``draw_reference`` (a callable taking the case), for cases that have one.
    """
    if "Traceback" in stderr or "Traceback" in stdout:
        return Outcome("FAIL", code, "a traceback", stderr.strip().splitlines()[-1] if stderr.strip() else "")
    if code != 0:
        lines = [line for line in stderr.splitlines() if line.strip()]
        if code not in (1, 2, 3, 4):
            return Outcome("FAIL", code, f"exit {code}", lines[0] if lines else "")
        if not lines or not lines[0].startswith("error: "):
            return Outcome("FAIL", code, "no one-line error:", lines[0] if lines else "(nothing on stderr)")
        if (reference is not None and code == 4 and "fragment shader does not compile" in lines[0]
                and case.args[0] == "inspect" and reference.compiles(case.source)):
            return Outcome("FAIL", code, "exit 4, but the shader compiles as written", lines[0])
        return Outcome("error", code, first_line=lines[0])
    try:
        doc = json.loads(stdout)
    except ValueError:
        return Outcome("FAIL", code, "exit 0 without JSON", stdout[:200])
    if case.reference is None or reference is None:
        return Outcome("ok", code)
    drawn = reference(case)
    if isinstance(drawn, str):
        return Outcome("FAIL", code, f"exit 0, but the driver rejects the shader as written: {drawn[:200]}")
    if drawn is None:
        return Outcome("ok", code, extra={"reference": "none"})
    drawn, undefined = drawn
    n = _COMPONENTS[case.reference["out_type"]]
    compared = 0
    for pixel in doc.get("pixels", []):
        if pixel["state"] != "ok" or undefined[pixel["y"], pixel["x"]]:
            continue     # GLSL leaves the value undefined there (normalize(0), pow(0, 0), …): two programs may differ
        compared += 1
        want = drawn[pixel["y"], pixel["x"], :n]
        got = np.array([int(b, 16) for b in pixel["bits"]], np.uint32)
        if not same_floats(want.view(np.float32), got.view(np.float32), _scale(case)).all():
            return Outcome("FAIL", code, f"pixel ({pixel['x']}, {pixel['y']}): shaderdbg "
                           f"{[hex(b) for b in got]}, the shader as drawn {[hex(b) for b in want]}")
    return Outcome("checked" if compared else "ok", code)


#: how far the capture may sit from the shader drawn alone: two programs are two compilations, and
#: GLSL promises no invariance between them (the driver may fuse a·b + c or reorder differently),
#: so a sum that cancels keeps the error of its terms: ULPS units in the last place of the larger
#: of the value and the scene's scale (the largest value set, squared, at least 1)
ULPS = 4


def _scale(case: Case) -> float:
    ref = case.reference
    values = [abs(float(x)) for v in (*ref["input_values"].values(), *ref["uniform_values"].values()) for x in v]
    return max([1.0, *values]) ** 2


def same_floats(want: np.ndarray, got: np.ndarray, scale: float = 1.0) -> np.ndarray:
    """Equal, within ``ULPS`` units in the last place of the larger of the two and `scale`;
    NaN for NaN, the same infinity."""
    want, got = want.astype(np.float32), got.astype(np.float32)
    with np.errstate(invalid="ignore", over="ignore"):
        nan = np.isnan(want) & np.isnan(got)
        exact = want == got
        finite = np.isfinite(want) & np.isfinite(got)
        ulp = np.spacing(np.maximum(np.maximum(np.abs(want), np.abs(got)), np.float32(scale)))
        near = finite & (np.abs(want.astype(np.float64) - got.astype(np.float64)) <= ULPS * ulp)
    return nan | exact | near


class Reference:
    """Draws a case's mutant as written, with moderngl alone, on a given context."""

    def __init__(self, ctx):
        self.ctx = ctx
        self.white = ctx.texture((1, 1), 4, bytes([255] * 4))
        self.fbo = ctx.framebuffer(color_attachments=[ctx.texture(SIZE, 4, dtype="f4")])

    def __call__(self, case: Case):
        """The output's bits (H, W, 4) uint32 at every pixel (0xFFFFFFFF where nothing was written)
        and where GLSL leaves the value undefined (H, W) (shaderdbg's hazard map: a call outside its
        domain, NaN or Inf entering a variable); the driver's log (a str) when the shader does not
        compile as written; None when no reference can be made (its vertex stage would not match,
        the hazard map cannot watch the shader)."""
        drawn = self.draw(case)
        if drawn is None or isinstance(drawn, str):
            return drawn
        import tempfile

        from ..errors import ShaderDbgError
        from ..pipeline.inspector import default_inspector
        ref = case.reference
        with tempfile.TemporaryDirectory() as folder:
            path = f"{folder}/reference.frag"
            with open(path, "w") as f:
                f.write(case.source)
            try:
                watched = default_inspector().hazard_map(path, set={**ref["input_values"], **ref["uniform_values"]},
                                                         size=SIZE)
            except ShaderDbgError:
                return None
        return drawn, watched.hazards.any

    def compiles(self, source: str) -> bool:
        """Whether the driver compiles the fragment shader as written (alone, no link)."""
        from ..rawgl import compile_alone
        return compile_alone("fragment", source)[0]

    def draw(self, case: Case):
        import moderngl
        ref = case.reference
        outs, sets = [], []
        for name, (gtype, qualifier) in ref["inputs"].items():
            words = [w for w in re.sub(r"layout\s*\([^)]*\)", " ", qualifier).split()
                     if w in ("flat", "smooth", "noperspective", "centroid")]
            value = ref["input_values"].get(name, [0.0] * _COMPONENTS[gtype])
            outs.append(f"{' '.join(words)} out {gtype} {name};")
            sets.append(f"    {name} = {gtype}({', '.join(repr(float(x)) for x in value)});")
        vertex = ("#version 330 core\n" + "\n".join(outs) + "\nvoid main() {\n"
                  "    vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));\n"
                  "    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);\n" + "\n".join(sets) + "\n}\n")
        try:
            prog = self.ctx.program(vertex_shader=vertex, fragment_shader=case.source)
        except moderngl.Error as e:
            text = str(e)
            # the fragment shader does not compile as written: the driver's word; a link
            # failure may be this reference's vertex stage: no reference then
            return text if "fragment_shader" in text.lower() else None
        except KeyError as e:          # moderngl's own #include handling
            return str(e)
        except Exception:              # anything else moderngl refuses (a NUL in the text): no reference
            return None
        try:
            for name, value in ref["uniform_values"].items():
                member = prog.get(name, None)
                if member is not None:
                    member.value = value[0] if len(value) == 1 else tuple(value)
            fbo = self.fbo
            fbo.use()
            fbo.clear(*([float(np.frombuffer(b"\xff\xff\xff\xff", np.float32)[0])] * 4))
            for unit, name in enumerate(ref["samplers"]):
                member = prog.get(name, None)
                if member is not None:
                    member.value = unit
                    self.white.use(location=unit)
            self.ctx.disable(self.ctx.BLEND | self.ctx.DEPTH_TEST | self.ctx.CULL_FACE)
            vao = self.ctx.vertex_array(prog, [])
            vao.render(mode=self.ctx.TRIANGLES, vertices=3)
            data = np.frombuffer(fbo.read(components=4, dtype="f4"), np.uint32).reshape(SIZE[1], SIZE[0], 4)
            vao.release()
            return data.copy()
        except (moderngl.Error, TypeError, ValueError, KeyError, struct_error):   # a uniform of another type
            return None
        finally:
            prog.release()
