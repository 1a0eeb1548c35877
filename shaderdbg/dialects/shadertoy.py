"""Shadertoy's Image pass: ``mainImage`` and no ``main``, its uniforms (iTime, iChannel0…) as inputs with the page's defaults."""

from __future__ import annotations

import re

from .. import resources
from ..errors import Unsupported
from ..scene.spec import load_image
from .es import DESKTOP, extensions, gl_es
from .model import Dialect, Fault, Input
from .tree import Edits, first_code, nodes

#: before the source of a shader with no #version: Shadertoy's GLSL ES 3.00 as desktop 3.30, with
#: the macro its pages define (line 1 of the source stays line 1)
PREAMBLE = "#version 330 core\n#define HW_PERFORMANCE 1\n#line 1 0\n"
OUTPUT = "sdbg_fragColor"
#: the date shaderdbg holds iDate at (Shadertoy gives today's: year, month from 0, day, seconds)
DATE = (2000.0, 0.0, 1.0, 0.0)
#: the passes that draw into something other than the screen
OTHER_PASSES = {"mainSound": "a Sound pass", "mainCubemap": "a Cube A pass", "mainVR": "a VR entry point"}


def _defaults() -> dict[str, Input]:
    return {
        "iResolution": Input("iResolution", "vec3", lambda spec: (*map(float, spec.size), 1.0),
                             "the frame's width, height, 1"),
        "iTime": Input("iTime", "float", 0.0),
        "iTimeDelta": Input("iTimeDelta", "float", 1.0 / 60.0),
        "iFrameRate": Input("iFrameRate", "float", 60.0),
        "iFrame": Input("iFrame", "int", 0),
        "iMouse": Input("iMouse", "vec4", (0.0, 0.0, 0.0, 0.0)),
        "iDate": Input("iDate", "vec4", DATE, "2000-01-01 00:00 (year, month from 0, day, seconds)"),
        "iSampleRate": Input("iSampleRate", "float", 44100.0),
        **{f"iChannelTime[{i}]": Input(f"iChannelTime[{i}]", "float", 0.0) for i in range(4)},
        **{f"iChannelResolution[{i}]": Input(f"iChannelResolution[{i}]", "vec3", _channel_size(i),
                                             f"iChannel{i}'s width, height, 1") for i in range(4)},
    }


def _channel_size(i: int):
    def size(spec):
        file = spec.textures.get(f"iChannel{i}")
        if file is None:
            return (1.0, 1.0, 1.0)      # the 1x1 default texture an unbound sampler reads
        h, w = load_image(file).shape[:2]
        return (float(w), float(h), 1.0)
    return size


def translate(source: str, info, root, stage: str, specialize: dict) -> Dialect | None:
    """A Shadertoy Image pass's desktop source; None for a shader with a ``main`` that declares
    what it reads (one with a ``main`` calling ``mainImage`` that reads Shadertoy's uniforms
    undeclared, as some offline players keep them, is a Shadertoy pass too)."""
    # a main only under #ifdef (an offline player's, GRIMOIRE's) is not compiled here
    has_main = any(n.type == "function_definition" and _defines(n, "main", source) for n in root.children)
    image = [f for f in info.functions if f.name == "mainImage"]
    if not image:
        other = next((f for f in info.functions if f.name in OTHER_PASSES), None)
        if other is not None and not has_main:
            raise Fault(other.line,
                        f"this is {OTHER_PASSES[other.name]} of a Shadertoy shader ({other.name}); shaderdbg runs "
                        f"the Image pass (mainImage) only.")
        return None
    if len(image) > 1:
        raise Fault(image[1].line, "a second mainImage: this file holds several Shadertoy passes (Buffer A…, "
                                    "Image); multi-pass shaders are not supported: give each pass its own file, and "
                                    "a buffer the Image pass reads as an image (--texture iChannel0=buffer.png).")
    if info.version is not None and not (info.version_profile == "es" and info.version in DESKTOP):
        return None
    e = Edits(source)
    extensions(e, root)
    gl_es(e, root)      # Shadertoy is WebGL 2: GLSL ES
    declared = {v.name for v in info.globals} | {f.name for f in info.functions}
    used = {e.text(n) for n in nodes(root) if n.type == "identifier"}
    # a macro's body is text to the parse: #define T iTime reads iTime
    used |= {w for n in nodes(root) if n.type == "preproc_arg" for w in re.findall(r"\w+", e.text(n))}
    used -= declared
    library = resources.glsl("shadertoy")
    uniforms, wrapper = library.split("//main\n")
    lines = [l for l in uniforms.splitlines() if l.startswith("uniform")]
    mine = [l for l in lines if re.search(r"(\w+)(\[\d+\])?;$", l).group(1) in used]
    cubes = _cube_channels(e, root, info)
    mine = [l.replace("sampler2D", "samplerCube") if l.split()[-1].rstrip(";") in cubes else l for l in mine]
    names = [re.search(r"(\w+)(\[\d+\])?;$", l).group(1) for l in mine]
    if has_main and not names:
        return None
    if mine:
        at = first_code(root, e.data, info.first_declaration)
        e.replace((at, at), " ".join(mine) + " ", "Shadertoy uniforms", " ".join(mine))
    if not has_main:
        e.replace((len(e.data), len(e.data)), "\n" + wrapper.strip(), "mainImage",
                  f"called by a main() with gl_FragCoord.xy, writing out vec4 {OUTPUT}")
    preamble = ""
    if info.version is not None:
        version = next(n for n in root.children if n.type == "preproc_version")
        e.replace(version, "#version 330 core", e.text(version).strip(), "#version 330 core")
    else:
        preamble = PREAMBLE
    inputs = {p: i for p, i in _defaults().items() if re.split(r"\[", p)[0] in names}
    return Dialect("shadertoy", "Shadertoy", e.applied(), source, stage, 330, preamble, e.summary(),
                   renamed={} if has_main else {OUTPUT: "fragColor"}, inputs=inputs,
                   functions=() if has_main else ("main",))



#: the built-in lookups whose second argument is the coordinate; functions that keep their argument's size
_LOOKUPS = {"texture", "textureLod", "textureGrad", "textureProj"}
_KEEPS_SIZE = {"normalize", "reflect", "refract", "abs", "sign", "floor", "fract", "mod", "min", "max", "clamp",
               "mix", "sin", "cos", "pow", "exp", "sqrt", "inversesqrt", "faceforward", "radians", "degrees"}


def _cube_channels(e: Edits, root, info) -> set[str]:
    """The channels read with a 3-component coordinate (``texture(iChannel1, dir)``): Shadertoy's cube
    maps, which are samplerCube; the others are sampler2D."""
    cubes = set()
    for n in nodes(root):
        if n.type != "function_call" or not n.children or e.text(n.children[0]) not in _LOOKUPS:
            continue
        args = next((c for c in n.children if c.type == "argument_list"), None)
        named = [c for c in args.named_children] if args is not None else []
        if len(named) >= 2 and named[0].type == "identifier" and re.fullmatch(r"iChannel\d", e.text(named[0])) \
                and _size(e, named[1], info) == 3:
            cubes.add(e.text(named[0]))
    return cubes


def _size(e: Edits, node, info) -> int | None:
    """How many components an expression has, where the parse can tell (None: it cannot)."""
    if node.type == "parenthesized_expression" and node.named_children:
        return _size(e, node.named_children[0], info)
    if node.type == "identifier":
        types = {v.type for v in info.named(e.text(node))}
        return _components(types.pop()) if len(types) == 1 else None
    if node.type == "field_expression":
        last = node.named_children[-1] if node.named_children else None
        swizzle = e.text(last) if last is not None and last.type == "field_identifier" else ""
        return len(swizzle) if re.fullmatch(r"[xyzw]{1,4}|[rgba]{1,4}|[stpq]{1,4}", swizzle) else None
    if node.type == "function_call" and node.children:
        callee = e.text(node.children[0]).replace(" ", "")
        args = next((c for c in node.children if c.type == "argument_list"), None)
        first = args.named_children[0] if args is not None and args.named_children else None
        if _components(callee):
            return _components(callee)
        if callee == "cross":
            return 3
        if callee in _KEEPS_SIZE and first is not None:
            return _size(e, first, info)
        f = info.function(callee)
        return _components(f.return_type) if f is not None else None
    if node.type == "binary_expression":
        sizes = [_size(e, c, info) for c in node.named_children]
        known = [s for s in sizes if s]
        return max(known) if known and (len(known) == len(sizes) or max(known) > 1) else None   # vec3 * x: vec3
    return None


def _components(type_name: str) -> int | None:
    m = re.fullmatch(r"[biu]?vec([234])", type_name)
    return int(m.group(1)) if m else 1 if type_name in ("float", "int", "uint", "bool") else None


def check_channels(spec) -> None:
    """A channel given a shader is a buffer pass: say that multi-pass is out of reach.

    Raises:
        Unsupported: ``--texture iChannel0=buffer_a.frag``.
    """
    for name, file in spec.textures.items():
        if name.startswith("iChannel") and str(file).lower().endswith((".frag", ".glsl", ".fs", ".vert")):
            raise Unsupported(f"--texture {name}={file}: a shader as a channel is a Shadertoy buffer pass; "
                              f"multi-pass shaders are not supported: render that buffer to an image and give "
                              f"the image (--texture {name}=buffer.png).")


def _defines(node, name: str, source: str) -> bool:
    """Whether a top-level function definition defines `name`."""
    decl = next((c for c in node.children if c.type == "function_declarator"), None)
    ident = next((c for c in decl.children if c.type == "identifier"), None) if decl is not None else None
    return ident is not None and source.encode()[ident.start_byte:ident.end_byte].decode() == name
