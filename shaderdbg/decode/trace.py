"""A trace's log words to records: per pixel, in execution order, each record's site, type and value bits."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..types import GLSL_TYPES, KIND_DTYPES, GlslType, type_by_code

#: words of a pixel's header: kept, needed, lost records (bit 31: discarded)
HEADER = 3
DISCARDED_BIT = 0x80000000
#: components of each type code (code 0: a mark without a value)
_COMPONENTS = np.array([0] + [t.components for t in GLSL_TYPES] + [0] * (32 - 1 - len(GLSL_TYPES)), np.int64)


@dataclass
class Log:
    """The decoded logs of the traced pixels, records in execution order.

    Attributes:
        sites: (P, R) the site id of each record (0 past a pixel's last record).
        codes: (P, R) its type code (0: a mark, no value).
        bits: (P, R, 16) its components' 32-bit patterns (matrices column by column).
        counts: (P,) records kept per pixel.
        lost: (P,) records that did not fit the capacity (the kept ones are the run's first).
        needed: (P,) words the whole run needed (header included): the capacity that would keep all.
        discarded: (P,) the fragment hit `discard`.
    """

    sites: np.ndarray
    codes: np.ndarray
    bits: np.ndarray
    counts: np.ndarray
    lost: np.ndarray
    needed: np.ndarray
    discarded: np.ndarray

    def value(self, p: int, r: int) -> tuple[GlslType | None, np.ndarray | None]:
        """Record r of pixel p as (type, typed components); (None, None) for a mark."""
        gtype = type_by_code(int(self.codes[p, r]))
        if gtype is None:
            return None, None
        return gtype, typed(self.bits[p, r, :gtype.components], gtype)


def typed(bits: np.ndarray, gtype: GlslType) -> np.ndarray:
    """32-bit patterns as the values of a type (bools from 0/1)."""
    if gtype.kind == "bool":
        return bits != 0
    return bits.astype(np.uint32).view(KIND_DTYPES[gtype.kind])


def decode_log(rows: np.ndarray) -> Log:
    """Parse each pixel's header and variable-length records (``glsl/trace.glsl``), all pixels at once.

    Args:
        rows: (P, W) uint32, one pixel's header and log a row.

    Returns:
        The Log.
    """
    rows = np.asarray(rows, np.uint32)
    p, width = rows.shape
    kept = np.minimum(rows[:, 0].astype(np.int64), width - HEADER)
    stream = rows[:, HEADER:]
    pos = np.zeros(p, np.int64)
    pixels = np.arange(p)
    sites, codes, bits = [], [], []
    while True:
        live = pos < kept
        if not live.any():
            break
        head = np.where(live, stream[pixels, np.minimum(pos, width - HEADER - 1)], 0).astype(np.int64)
        code = head & 31
        n = np.where(live, _COMPONENTS[code], 0)
        idx = np.minimum(pos[:, None] + 1 + np.arange(16), width - HEADER - 1)
        comps = np.where(np.arange(16) < n[:, None], stream[pixels[:, None], idx], 0)
        sites.append(np.where(live, head >> 5, 0))
        codes.append(np.where(live, code, 0))
        bits.append(comps)
        pos = np.where(live, pos + 1 + n, pos)
    r = len(sites)
    return Log(np.stack(sites, 1) if r else np.zeros((p, 0), np.int64),
               np.stack(codes, 1) if r else np.zeros((p, 0), np.int64),
               np.stack(bits, 1).astype(np.uint32) if r else np.zeros((p, 0, 16), np.uint32),
               (np.stack(sites, 1) > 0).sum(1) if r else np.zeros(p, np.int64),
               (rows[:, 2] & ~np.uint32(DISCARDED_BIT)).astype(np.int64),
               rows[:, 1].astype(np.int64) + HEADER,
               (rows[:, 2] & np.uint32(DISCARDED_BIT)) != 0)
