"""What the compiler is given, line for line the user's: the preprocessor's tokens laid back on their
lines, and a map from every column of a changed line to the user's own line and column."""

from __future__ import annotations

import bisect
import re
from dataclasses import dataclass, field
from typing import NamedTuple

from .cpp import Run, logical_line

#: characters a Python split counts as line ends and GLSL does not: blanks to the lexer
_ODD_BREAKS = re.compile(r"[\r\x0b\x0c\x1c-\x1e\x85\u2028\u2029]")
#: a C trigraph (GLSL has none; only a comment can hold one): kept from the lexer, which would replace it
_TRIGRAPH = re.compile(r"\?\?(?=[=/'()!<>\-])")


class Segment(NamedTuple):
    """One token of a changed line: its columns there and where it came from (0-based columns).

    Attributes:
        start, end: its columns on the line compiled.
        line, column: the user's line and column it stands for.
        exact: whether it is the user's own text (an argument, a plain token): columns inside it
            count on; else a macro's replacement, all of it at the macro's name.
    """

    start: int
    end: int
    line: int
    column: int
    exact: bool


@dataclass
class LineMap:
    """Line N of the compiled text is the user's line N; within a line changed by a macro, columns move.

    Attributes:
        changed: line -> its segments, for each line whose text differs from the user's.
    """

    changed: dict[int, list[Segment]] = field(default_factory=dict)

    def position(self, line: int, column: int) -> tuple[int, int]:
        """The user's line and column of a position in the compiled text (both 1-based).

        Args:
            line: a line of the compiled text.
            column: a column on it (1-based).

        Returns:
            (line, column) in the user's text: a macro's replacement at the macro's name, a macro
            argument at its own text (which may stand on a later line of the invocation).
        """
        segments = self.changed.get(line)
        if not segments:
            return line, column
        starts = [s.start for s in segments]
        s = segments[max(0, bisect.bisect_right(starts, column - 1) - 1)]
        offset = min(max(column - 1 - s.start, 0), s.end - s.start) if s.exact else 0
        return s.line, s.column + offset + 1


def lexed_lines(user: str) -> tuple[list[str], list[str]]:
    """The user's lines, and the same lines as the preprocessor lexes them (same columns).

    Args:
        user: the shader's text without its byte-order mark.

    Returns:
        (lines as written, lines without line-end blanks, odd line breaks as spaces).
    """
    lines = user.split("\n")
    if lines and lines[-1] == "":
        lines.pop()
    return lines, [_TRIGRAPH.sub("? ", _ODD_BREAKS.sub(" ", line)).rstrip() for line in lines]


def lay_out(run: Run, lines: list[str], lexed: list[str]) -> tuple[str, LineMap, list[str]]:
    """Lay the output tokens on the user's lines.

    A token goes on the line it came from (a macro's replacement on the macro's line); a line whose
    tokens are those the user wrote is the user's line as written; a directive's line or a line in a
    branch not compiled is empty.

    Args:
        run: the preprocessor's run.
        lines, lexed: from ``lexed_lines``.

    Returns:
        (the compiled text, its LineMap, the identifiers it compiles).
    """
    starts = [0]
    for text in lexed:
        starts.append(starts[-1] + len(text) + 1)
    tokens = run.tokens
    plain = [not getattr(t, "expanded_from", None) for t in tokens]
    regions = _regions(tokens, plain, lexed, starts)
    out: dict[int, list[str]] = {}
    segments: dict[int, list[Segment]] = {}
    width: dict[int, int] = {}
    identifiers: list[str] = []
    cur = 1
    for i, t in enumerate(tokens):
        if t.type == "CPP_LINECONT" or plain[i] and t.type == "CPP_WS" and "\n" in t.value:
            continue       # a line's end is where the next token's line begins
        line = max(t.lineno, cur)
        value = t.value if plain[i] else re.sub(r"\s+", " ", str(t.value))
        if plain[i]:
            where, exact = _at(t.lexpos, starts), True
        else:
            lo, hi = regions[i]
            where, exact = (_at(t.lexpos, starts), True) if lo <= t.lexpos < hi else (_at(lo, starts), False)
        if t.type == "CPP_ID" and t.value in ("__LINE__", "__FILE__"):
            value = str(logical_line(run.lines, line)[0 if t.value == "__LINE__" else 1])
            exact = False
        elif t.type == "CPP_ID":
            identifiers.append(str(value))
        for k, piece in enumerate(str(value).split("\n")):
            if k:
                line, where = line + 1, (where[0] + 1, 0)
            col = width.get(line, 0)
            out.setdefault(line, []).append(piece)
            segments.setdefault(line, []).append(Segment(col, col + len(piece), where[0], where[1], exact))
            width[line] = col + len(piece)
        cur = line
    text, changed = [], {}
    for n, (written, bare) in enumerate(zip(lines, lexed), start=1):
        made = "".join(out.get(n, []))
        made = made if made.strip() else ""        # a directive's line, a line of a branch left out
        if made == bare:
            text.append(written)
        else:
            text.append(made)
            changed[n] = segments.get(n, [])
    return "\n".join(text) + "\n", LineMap(changed), identifiers


def _at(offset: int, starts: list[int]) -> tuple[int, int]:
    """(line, 0-based column) of an offset into the lexed text."""
    line = bisect.bisect_right(starts, offset)
    return line, offset - starts[line - 1]


def _regions(tokens, plain, lexed, starts) -> dict[int, tuple[int, int]]:
    """For each expanded token, the user's text its invocation spans (from the first character after
    the plain token before it to the plain token after it): an argument's token lies inside it."""
    out = {}
    end_before, pending = 0, []
    total = starts[-1]
    for i, t in enumerate(tokens):
        if plain[i]:
            if pending:
                for j in pending:
                    out[j] = (end_before, t.lexpos)
                pending = []
            if t.type not in ("CPP_WS",):
                end_before = t.lexpos + len(str(t.value))
        else:
            pending.append(i)
    for j in pending:
        out[j] = (end_before, total)
    joined = "\n".join(lexed)
    for j, (lo, hi) in out.items():     # the invocation begins at its first character, not the blank before
        while lo < hi and lo < len(joined) and joined[lo] in " \t\n":
            lo += 1
        out[j] = (lo, hi)
    return out
