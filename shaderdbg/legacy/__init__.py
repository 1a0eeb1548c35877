"""legacy: a GLSL 1.x shader in, a core 3.30 one out (same lines), with the fixed-function state that feeds it."""

from .builtins import BUILTINS, CORE, DATA_KINDS, PREFIX, leaf_type, library, written_as
from .feed import attach, link_sizes, prepare, prepare_stages
from .state import LegacyState, fixed_function_state
from .translate import Translation, own_names, parsed, translate

__all__ = ["translate", "parsed", "Translation", "own_names", "prepare", "prepare_stages", "link_sizes", "attach",
           "LegacyState", "fixed_function_state", "BUILTINS", "CORE", "DATA_KINDS", "PREFIX", "leaf_type", "library", "written_as"]
