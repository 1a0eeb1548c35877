"""The pipeline end to end: a shader and a probe in, an Inspection (or a VertexInspection) out."""

from .inspector import Inspector, default_inspector, inspect, set_default_inspector, variables
from .results import Inspection, PixelValue
from .shader import Shader, load

__all__ = ["Inspector", "default_inspector", "set_default_inspector", "inspect", "variables", "Inspection",
           "PixelValue", "Shader", "load"]
