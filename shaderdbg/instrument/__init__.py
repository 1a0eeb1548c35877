"""instrument: a parse and a probe in, a new source and its capture plan out (and the hazard map's wrappers)."""

from .plan import CapturePlan, Probe, leaf_paths, path_type, plan_capture
from .rewrite import Extension, Instrumented, instrument, site_edits

__all__ = ["Probe", "CapturePlan", "plan_capture", "path_type", "leaf_paths", "instrument", "Instrumented",
           "Extension", "site_edits"]
