"""Frame maps read from one whole-frame trace: which lines ran where and how often, the side each
branch took per pixel, loop trip counts, and statements executed per pixel (the cost map)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..instrument.trace import LOOPS
from .trace import Trace


@dataclass
class LineCoverage:
    """One source line: how many pixels ran it, and how many times in all (a line runs as often as
    its most frequent record, e.g. a loop's condition)."""

    line: int
    text: str
    pixels: int
    runs: int
    map: np.ndarray          # (H, W) runs per pixel


@dataclass
class BranchCoverage:
    """One `if` or `?:`: the pixels that took each side (at least once), and how often each was taken."""

    line: int
    construct: str
    true_pixels: int
    false_pixels: int
    true: int
    false: int
    map: np.ndarray          # (H, W) times taken true; -1 where never evaluated


@dataclass
class LoopCoverage:
    """One loop: its trip count (iterations) per pixel."""

    line: int
    construct: str
    trips: np.ndarray        # (H, W); 0 where it ran no iteration (or never ran)

    @property
    def stats(self) -> dict:
        return {"min": int(self.trips.min()), "max": int(self.trips.max()), "mean": float(self.trips.mean())}


@dataclass
class Coverage:
    """The frame's coverage: per line, per branch, per loop, and the statements each pixel ran."""

    shader: str
    size: tuple[int, int]
    lines: list[LineCoverage]
    branches: list[BranchCoverage]
    loops: list[LoopCoverage]
    cost: np.ndarray         # (H, W) steps executed per pixel
    overflow: int            # pixels whose log did not hold their whole run (their counts are a floor)
    mechanism: str


def coverage(trace: Trace) -> Coverage:
    """Work the frame maps out of a whole-frame trace.

    Args:
        trace: ``Inspector.trace(…, at=None)``.

    Returns:
        The Coverage; maps are (H, W), row 0 the bottom row.
    """
    w, h = trace.size
    log, plan = trace.log, trace.plan
    n_sites = len(plan.sites) + 1
    pixels = np.arange(len(trace.pixels))[:, None]
    valid = log.sites > 0
    flat = (pixels * n_sites + log.sites)[valid]
    counts = np.bincount(flat, minlength=len(trace.pixels) * n_sites).reshape(len(trace.pixels), n_sites)
    first = log.components(np.repeat(pixels[:, 0], log.sites.shape[1]), np.tile(np.arange(log.sites.shape[1]),
                                                                              len(trace.pixels)), 1)
    truth = (first[:, 0].reshape(log.sites.shape) != 0) & valid
    trues = np.bincount((pixels * n_sites + log.sites)[truth], minlength=counts.size).reshape(counts.shape)
    lines_of: dict[int, list[int]] = {}
    for s in plan.sites:
        if s.kind != "loop":
            lines_of.setdefault(s.line, []).append(s.id)
    source = trace.source.splitlines()
    lines = []
    for line, ids in sorted(lines_of.items()):
        runs = counts[:, ids].max(axis=1)
        lines.append(LineCoverage(line, source[line - 1].strip() if line <= len(source) else "",
                                  int((runs > 0).sum()), int(runs.sum()), runs.reshape(h, w)))
    branches, loops = [], []
    for s in plan.sites:
        if s.kind == "branch" and s.name in ("if", "?:"):
            ran, yes = counts[:, s.id], trues[:, s.id]
            branches.append(BranchCoverage(s.line, s.name, int((yes > 0).sum()), int((ran - yes > 0).sum()),
                                           int(yes.sum()), int((ran - yes).sum()),
                                           np.where(ran > 0, yes, -1).reshape(h, w)))
        elif s.kind == "branch" and s.name in LOOPS.values() and s.id in plan.loops.values():
            trips = trues[:, s.id] + (1 if s.name == "do" else 0) * (counts[:, s.loop] > 0)
            loops.append(LoopCoverage(s.line, s.name, trips.reshape(h, w)))
    marks = [s.id for s in plan.sites if s.kind == "loop"]
    cost = counts[:, 1:].sum(axis=1) - counts[:, marks].sum(axis=1)
    return Coverage(trace.shader, trace.size, lines, branches, loops, cost.reshape(h, w),
                    int((log.lost > 0).sum()), trace.mechanism)
