"""Shaders written for GLSL ES (WebGL), Shadertoy or Vulkan, as desktop GLSL: a pre-pass before the legacy translation and the parse."""

from __future__ import annotations

import dataclasses
import re

import numpy as np

from .. import legacy
from ..errors import BadValue, Unsupported
from ..scene.spec import SceneSpec, value_of
from ..syntax.model import ShaderInfo
from ..syntax.tree import parse, syntax_tree
from ..types import glsl_type
from . import es, shadertoy, vulkan
from .model import Change, Dialect, DialectState, Fault, Input, SpecConstant

__all__ = ["translate", "parsed", "reparse", "prepare", "Dialect", "DialectState", "Change", "Input", "SpecConstant",
           "Fault"]

# Each dialect's translation edits the parse tree without adding a newline (as legacy.py
# does), so line N of what is compiled is the user's line N and `--line N`, compile errors
# and reports speak of the user's lines. GLSL ES 1.00 then goes on through the legacy
# translation (its gl_FragColor, texture2D, varying are GLSL 1.10's); the others are
# ordinary desktop shaders from here on. What the translation declares is named sdbg_….


def translate(source: str, stage: str = "fragment", name: str = "<shader>",
              specialize: dict[str, str] | None = None) -> Dialect | None:
    """Recognise a GLSL ES, Shadertoy or Vulkan shader and translate it to desktop GLSL.

    Args:
        source: the shader's text.
        stage: "fragment" or "vertex".
        name: the shader's path or name, for messages.
        specialize: specialization constant -> the GLSL literal to compile it with.

    Returns:
        The Dialect, or None for a desktop shader (including GLSL 1.x, which legacy.py takes).

    Raises:
        Unsupported: what OpenGL cannot express (a subpass input, a bindless array, a
            Shadertoy buffer pass), at the user's line.
    """
    info = parse(source)
    tree = syntax_tree(source).root_node
    try:
        for module in (shadertoy, vulkan, es):
            d = module.translate(source, info, tree, stage, specialize or {})
            if d is not None:
                return dataclasses.replace(d, path=name)
    except Fault as f:
        text = info.line_text(f.line)
        raise Unsupported(f"{name}:{f.line}: {f.message}", f"  {f.line} | {text.strip()}") from None
    return None


def parsed(source: str, name: str, stage: str = "fragment", sizes: dict[str, int] | None = None
           ) -> tuple[ShaderInfo, "legacy.Translation | None", Dialect | None]:
    """The parse the pipeline works on, the legacy translation and the dialect of a shader.

    Args:
        source, name: the shader's text and name.
        stage: "fragment" or "vertex".
        sizes: the least sizes of built-in arrays (``legacy.link_sizes``).

    Returns:
        (parse, legacy translation or None, dialect or None).
    """
    d = translate(source, stage, name)
    if d is None or d.legacy:
        info, translation = legacy.parsed(d.source if d else source, name, stage, sizes)
        return info, translation, d
    return reparse(d), None, d


def reparse(d: Dialect) -> ShaderInfo:
    """The parse of a dialect's translation, as the desktop version it is compiled as."""
    info = parse(d.source)
    mine = [s for s in info.statements if s.function not in d.functions]
    kept = [v for v in info.globals if v.name not in d.hidden]
    functions = info.functions
    if "main" in d.functions:      # ours is the last main: one of the user's, under an #ifdef, is not compiled
        ours = [f for f in functions if f.name == "main"][-1]
        functions = [f for f in functions if f.name != "main" or f is ours]
    return dataclasses.replace(info, version=d.version, version_profile="core", statements=mine, globals=kept,
                               functions=functions)


def prepare(d: Dialect | None, spec: SceneSpec) -> tuple[Dialect | None, SceneSpec, DialectState | None]:
    """A scene for a dialect shader: specialization constants given with --set re-specialize the
    source; the dialect's inputs not given are held at their defaults.

    Args:
        d: the shader's dialect (None: a desktop shader, returned as it is).
        spec: the scene in the user's names (its size already chosen).

    Returns:
        (the dialect, re-specialized when a constant was given; the spec; the state for reports).

    Raises:
        BadValue: a specialization constant swept, or given a value of the wrong type.
    """
    if d is None:
        return None, spec, None
    if d.name == "shadertoy":
        shadertoy.check_channels(spec)
    given = {p.replace(" ", "") for table in (spec.set, spec.vary, spec.vary_y) for p in table}
    specialized = {}
    for option, table in (("--vary", spec.vary), ("--vary-y", spec.vary_y)):
        for path in table:
            if path.replace(" ", "") in d.specs:
                raise BadValue(f"cannot sweep specialization constant '{path}': it is compiled in; "
                               f"give it one value with --set (each value is a program of its own).")
    out_set = {}
    for path, raw in spec.set.items():
        s = d.specs.get(path.replace(" ", ""))
        if s is None:
            out_set[path] = raw
            continue
        value = value_of(raw, glsl_type(s.type), s.name)
        specialized[s.name] = _literal(value, s.type)
    if specialized:
        d = translate(d.user_source, d.stage, d.path, specialized)
    defaults = {}
    for path, i in d.inputs.items():
        root = re.split(r"[.\[]", path, maxsplit=1)[0]
        if path not in given and root not in given:
            defaults[path] = i.default(spec) if callable(i.default) else i.default
    out = dataclasses.replace(spec, set={**{p: _text(v) for p, v in defaults.items()}, **out_set})
    return d, out, DialectState(d, set(defaults), specialized)


def _literal(value: np.ndarray, type_name: str) -> str:
    v = np.ravel(value)[0]
    if type_name == "bool":
        return "true" if bool(v) else "false"
    if type_name == "uint":
        return f"{int(v)}u"
    if type_name == "int":
        return str(int(v))
    if not np.isfinite(v):
        raise BadValue(f"a specialization constant takes a finite number, not {v}.")
    return repr(float(np.float32(v)))


def _text(value) -> str:
    return ",".join(repr(float(x)) if isinstance(x, float) else str(x) for x in np.ravel(value))
