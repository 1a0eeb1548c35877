"""shaderdbg: make GLSL fragment shaders show their numbers.

    >>> import shaderdbg
    >>> result = shaderdbg.inspect("blinn_phong", "diffuse", set={"v_normal": "0,0,1"})
    >>> result.at(0, 0).value
"""

from .decode import ENCODINGS, GLSL_TYPES, GlslType, State
from .encodings import Encoding, Flag
from .errors import (BadValue, CompileError, NoContext, NoStatement, NotCapturable, NotInScope,
                     ShaderDbgError, ShaderNotFound, UnknownVariable, UsageError)
from .instrument import Probe
from .parse import ShaderInfo, parse
from .scene import SceneSpec
from .session import Inspection, Inspector, PixelValue, Shader, default_inspector, inspect, load, variables

__all__ = [
    "inspect", "variables", "load", "parse", "Inspector", "default_inspector", "Inspection",
    "PixelValue", "Shader", "ShaderInfo", "Probe", "SceneSpec", "State", "GlslType", "GLSL_TYPES",
    "ENCODINGS", "Encoding", "Flag", "ShaderDbgError", "UsageError", "BadValue", "CompileError", "NoContext",
    "NoStatement", "NotCapturable", "NotInScope", "ShaderNotFound", "UnknownVariable",
]
