"""--precision mediump=fp16 for an Inspector: the inspection run at full precision and as a 16-bit GPU would, compared."""

from __future__ import annotations

import dataclasses

from ..dialects import mediump
from .shader import Shader


def emulated(inspector, sh: Shader) -> Shader:
    """The shader with mediump rounded to fp16 while `inspector` runs ``at_precision``'s emulated pass."""
    if not getattr(inspector, "_emulating", False):
        return sh
    info, wrapped = mediump.emulate(sh.info)
    inspector._wrapped = wrapped
    return dataclasses.replace(sh, info=info)


def at_precision(inspector, mode: str, args: dict):
    """``inspector.inspect(**args)`` with mediump as fp16, its ``precision`` saying how far it moved.

    Args:
        inspector: the Inspector.
        mode: "fp16" (``mediump.parse_mode``).
        args: the keywords of ``Inspector.inspect``, without ``precision``.
    """
    exact = inspector.inspect(**args)
    inspector._emulating, inspector._wrapped = True, 0
    try:
        insp = inspector.inspect(**args)
    finally:
        inspector._emulating = False
    insp.precision = mediump.compare(insp, exact, mode, inspector._wrapped)
    return insp
