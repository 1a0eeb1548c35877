"""shaderdbg: make GLSL fragment shaders show their numbers.

    >>> import shaderdbg
    >>> result = shaderdbg.inspect("blinn_phong", "diffuse", set={"v_normal": "0,0,1"})
    >>> result.at(0, 0).value
"""

from typing import TYPE_CHECKING

from .errors import (
    BadValue,
    CompileError,
    NoContext,
    NoStatement,
    NotCapturable,
    NotInScope,
    ShaderDbgError,
    ShaderNotFound,
    UnknownVariable,
    Unsupported,
    UsageError,
)

#: the rest of the API, imported on first use (PEP 562): `import shaderdbg.cli` for a command's
#: start-up, or `shaderdbg --help`, does not pay for numpy, moderngl and the grammar
_LAZY = {
    "ENCODINGS": "decode.encodings", "Encoding": "decode.encodings", "Flag": "decode.encodings",
    "Probe": "instrument.plan", "Inspector": "pipeline.inspector", "default_inspector": "pipeline.inspector",
    "inspect": "pipeline.inspector", "variables": "pipeline.inspector", "Inspection": "pipeline.results",
    "PixelValue": "pipeline.results", "Shader": "pipeline.shader", "load": "pipeline.shader",
    "SceneSpec": "scene.spec", "ShaderInfo": "syntax.model", "parse": "syntax.tree", "GLSL_TYPES": "types",
    "GlslType": "types", "State": "types",
}

if TYPE_CHECKING:       # what the names are, for readers and tools that do not run the code
    from .decode.encodings import ENCODINGS, Encoding, Flag
    from .instrument.plan import Probe
    from .pipeline.inspector import Inspector, default_inspector, inspect, variables
    from .pipeline.results import Inspection, PixelValue
    from .pipeline.shader import Shader, load
    from .scene.spec import SceneSpec
    from .syntax.model import ShaderInfo
    from .syntax.tree import parse
    from .types import GLSL_TYPES, GlslType, State


def __getattr__(name: str):
    import importlib
    if name in _LAZY:
        value = getattr(importlib.import_module(f".{_LAZY[name]}", __name__), name)
        globals()[name] = value
        return value
    try:        # a subpackage by attribute (shaderdbg.render after `import shaderdbg`), as before
        return importlib.import_module(f".{name}", __name__)
    except ModuleNotFoundError as e:
        if e.name != f"{__name__}.{name}":
            raise
    raise AttributeError(f"module 'shaderdbg' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted({*globals(), *_LAZY})


__all__ = [
    "inspect", "variables", "load", "parse", "Inspector", "default_inspector", "Inspection",
    "PixelValue", "Shader", "ShaderInfo", "Probe", "SceneSpec", "State", "GlslType", "GLSL_TYPES",
    "ENCODINGS", "Encoding", "Flag", "ShaderDbgError", "UsageError", "BadValue", "CompileError", "NoContext",
    "NoStatement", "NotCapturable", "NotInScope", "ShaderNotFound", "UnknownVariable", "Unsupported",
]
