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
        starts: (P, R) where each record starts in its pixel's stream (-1 past the last).
        stream: (P, W) the log words, read by ``components``.
        counts: (P,) records kept per pixel.
        lost: (P,) records that did not fit the capacity (the kept ones are the run's first).
        needed: (P,) words the whole run needed (header included): the capacity that would keep all.
        discarded: (P,) the fragment hit `discard`.
    """

    sites: np.ndarray
    codes: np.ndarray
    starts: np.ndarray
    stream: np.ndarray
    counts: np.ndarray
    lost: np.ndarray
    needed: np.ndarray
    discarded: np.ndarray

    def components(self, rows: np.ndarray, records: np.ndarray, n: int) -> np.ndarray:
        """(len(rows), n) uint32: the first n components' bits of record ``records[i]`` of pixel ``rows[i]``
        (zeros past a record's own components)."""
        rows, records = np.asarray(rows), np.asarray(records)
        first = np.maximum(self.starts[rows, records], 0) + 1
        words = self.stream[rows[:, None], np.minimum(first[:, None] + np.arange(n), self.stream.shape[1] - 1)]
        return np.where(np.arange(n) < _COMPONENTS[self.codes[rows, records]][:, None], words, np.uint32(0))

    def bits(self, p: int, r: int) -> np.ndarray | None:
        """Record r of pixel p: its components' bits (None for a mark)."""
        gtype = type_by_code(int(self.codes[p, r]))
        if gtype is None:
            return None
        return self.components(np.array([p]), np.array([r]), gtype.components)[0]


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
    stream = rows[:, HEADER:]
    last = max(width - HEADER - 1, 0)
    kept = np.minimum(rows[:, 0].astype(np.int64), width - HEADER)
    pixels = np.arange(p)
    pos = np.zeros(p, np.int64)
    starts = []
    # first the records' places (one head word per pixel and step), then every component at once
    while True:
        live = pos < kept
        if not live.any():
            break
        starts.append(np.where(live, pos, -1))
        heads = stream[pixels, np.minimum(pos, last)]
        pos = np.where(live, pos + 1 + _COMPONENTS[heads & 31], pos)
    if not starts:
        empty = np.zeros((p, 0), np.int64)
        return Log(empty, empty, empty - 1, stream, np.zeros(p, np.int64), _lost(rows),
                   rows[:, 1].astype(np.int64) + HEADER, _discarded(rows))
    at = np.stack(starts, axis=1)                                 # (P, R); -1 past a pixel's last record
    valid = at >= 0
    heads = np.where(valid, stream[pixels[:, None], np.maximum(at, 0)], 0).astype(np.int64)
    return Log(np.where(valid, heads >> 5, 0), heads & 31, at, stream, valid.sum(axis=1), _lost(rows),
               rows[:, 1].astype(np.int64) + HEADER, _discarded(rows))


def _lost(rows: np.ndarray) -> np.ndarray:
    return (rows[:, 2] & ~np.uint32(DISCARDED_BIT)).astype(np.int64)


def _discarded(rows: np.ndarray) -> np.ndarray:
    return (rows[:, 2] & np.uint32(DISCARDED_BIT)) != 0
