"""shaderdbg: make GLSL fragment shaders show their numbers.

    >>> import shaderdbg
    >>> result = shaderdbg.inspect("blinn_phong", "diffuse", set={"v_normal": "0,0,1"})
    >>> result.at(0, 0).value
"""

from .decode.encodings import ENCODINGS, Encoding, Flag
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
from .instrument.plan import Probe
from .pipeline.inspector import Inspector, default_inspector, inspect, variables
from .pipeline.results import Inspection, PixelValue
from .pipeline.shader import Shader, load
from .scene.spec import SceneSpec
from .syntax.model import ShaderInfo
from .syntax.tree import parse
from .types import GLSL_TYPES, GlslType, State

__all__ = [
    "inspect", "variables", "load", "parse", "Inspector", "default_inspector", "Inspection",
    "PixelValue", "Shader", "ShaderInfo", "Probe", "SceneSpec", "State", "GlslType", "GLSL_TYPES",
    "ENCODINGS", "Encoding", "Flag", "ShaderDbgError", "UsageError", "BadValue", "CompileError", "NoContext",
    "NoStatement", "NotCapturable", "NotInScope", "ShaderNotFound", "UnknownVariable", "Unsupported",
]
