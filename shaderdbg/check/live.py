"""Where a copy's value of a step can matter: the pixels a step is judged at, read from the copy's trace.

A value that differs from the paper only where nothing the copy computes afterwards reads it cannot be a
mistake: a copy that returns early wherever its unclamped ``NdotL`` is negative (``if (NdotL <= 0.0) return;``)
never uses the negative values, and its output there is the paper's. So a step is judged

- only where the copy went on to its statement: a pixel that returned from `main` (or was discarded) without
  running the step's line holds, if anything, a value the early return wrote (``frag_color = vec4(0.0);``), which
  the output's verdict judges;
- only where a later statement reads its variable: the assignments, calls and returns whose text names it. The
  condition of an ``if`` that reads it is no such use: a guard chooses what runs, and what runs is judged as its
  own step (a guard that lets too much or too little run fails there, or at the output).

A step whose variable no statement reads but an ``if`` (or the output, or a value whose reads the trace cannot
place: a helper's, a member's, one line's) is judged where it is computed, as before.

    keep = judged_at(trace, "NdotL", 15)     # (H, W) bool: where `NdotL` is read on, or None: everywhere
"""

from __future__ import annotations

import re

import numpy as np

#: a step's variable whose reads this module places: a `main` variable, or a vec4's rgb
_PLAIN = re.compile(r"(?P<root>[A-Za-z_]\w*)(?:\.(?:rgb|xyz))?")
#: the sites whose statements read what they name (a sub-expression's is its statement's)
_USES = ("assign", "call", "return", "statement", "discard", "branch")


def judged_at(trace, name: str, line: int | None) -> np.ndarray | None:
    """The pixels at which the copy's value of `name` (the step's variable, written at `line`) can matter.

    Args:
        trace: a whole-frame fragment trace of the copy (``pipeline.trace.Trace``).
        name: the step's variable in the copy.
        line: the line of the copy the step was found at.

    Returns:
        (H, W) bool, or None where the trace places nothing (every pixel is judged).
    """
    plain = _PLAIN.fullmatch(name)
    if plain is None or line is None or getattr(trace, "shader_stage", None) != "fragment" or \
            not hasattr(trace, "plan"):
        return None
    sites = [s for s in trace.plan.sites if s.function == "main"]
    root = plain.group("root")
    own = [s.id for s in sites if s.kind == "assign" and s.line == line and s.name and s.name.split(".")[0] == root]
    if not own:
        return None
    w, h = trace.size
    if len(trace.pixels) != w * h:
        return None
    log = trace.log

    def ran(ids: list[int]) -> np.ndarray:
        return np.isin(log.sites, ids).any(axis=1) if ids else np.zeros(len(trace.pixels), bool)

    whole = log.lost > 0                        # a log cut short says nothing of what ran later
    left = ran([s.id for s in sites if s.kind in ("return", "discard") and s.line < line])
    keep = whole | ~left | ran(own)
    reads = [s for s in sites if s.kind in _USES and s.id not in own and _reads(trace.source, s, root)]
    if any(s.kind != "branch" or s.name != "if" for s in reads):
        keep &= whole | ran([s.id for s in reads if s.kind != "branch" or s.name != "if"])
    return keep.reshape(h, w)


def _reads(source: str, site, root: str) -> bool:
    """Whether the statement (an ``if``'s condition) `site` records names `root` other than as what it assigns
    on its own (``root = …;``, not ``root += …;``)."""
    text = source.encode()[site.span[0]:site.span[1]].decode(errors="replace") if source else ""
    if site.text.split()[:1] != text.split()[:1]:   # spans of another text (a macro's expansion): its first line
        text = site.text
    if site.kind == "assign" and site.name and site.name.split(".")[0] == root:
        text = re.sub(rf"^\s*(?:\w+\s+)?{re.escape(root)}\b[\w.\[\]]*\s*=(?!=)", "", text)
    return re.search(rf"(?<![\w.]){re.escape(root)}\b", text) is not None
