"""Walking a parse tree and collecting the edits of a dialect's translation (none adds a newline)."""

from __future__ import annotations

from collections.abc import Iterator

from .model import Change


class Edits:
    """A source's bytes and the edits made to it, with the lines each kind of change touched."""

    def __init__(self, source: str):
        self.data = source.encode()
        self.edits: list[tuple[int, int, str]] = []
        self.changes: dict[tuple[str, str], set[int]] = {}

    def text(self, node) -> str:
        return self.data[node.start_byte:node.end_byte].decode()

    def replace(self, node_or_span, text: str, what: str = "", became: str = "") -> None:
        """Replace a node (or a byte span) by `text`; `what` and `became` name the change for reports."""
        start, end = node_or_span if isinstance(node_or_span, tuple) else (node_or_span.start_byte,
                                                                           node_or_span.end_byte)
        lost = self.data[start:end].count(b"\n") - text.count("\n")
        self.edits.append((start, end, text + "\n" * max(lost, 0)))     # every line stays on its line
        if what:
            self.changes.setdefault((what, became), set()).add(self.data[:start].count(b"\n") + 1)

    def applied(self) -> str:
        """The edited source; an edit inside a larger one (a layout in a declaration removed whole) is left out."""
        kept, end = [], -1
        for e in sorted(self.edits, key=lambda e: (e[0], -e[1])):
            if e[0] >= end or e[0] == e[1]:
                kept.append(e)
                end = max(end, e[1])
        out, pos = [], 0
        for start, end, text in sorted(kept, key=lambda e: (e[0], e[1])):
            out += [self.data[pos:start], text.encode()]
            pos = end
        return b"".join(out + [self.data[pos:]]).decode()

    def summary(self) -> list[Change]:
        return [Change(what, became, sorted(lines)) for (what, became), lines in self.changes.items()]


def nodes(root) -> Iterator:
    """Every node under `root`, in source order."""
    stack = [root]
    while stack:
        node = stack.pop()
        yield node
        stack.extend(reversed(node.children))


def line(node) -> int:
    return node.start_point[0] + 1


def first_code(root, data: bytes, first_declaration: int) -> int:
    """Where the translation's declarations go: before the first top-level declaration, or before an
    earlier comment that starts its own line (so they also come before code under an #ifdef that
    precedes the first declaration outside one). Never inside a directive's line.

    Args:
        root: the tree's root node; data: the source's bytes.
        first_declaration: the byte offset of the first top-level declaration (``ShaderInfo``).
    """
    # nothing may come before #version, nor (GLSL ES, Mesa) before an #extension
    floor = max((n.end_byte for n in root.children if n.type in ("preproc_version", "preproc_extension")), default=0)
    previous_end = 0
    for node in root.children:
        if node.start_byte >= first_declaration:
            break
        line_start = data.rfind(b"\n", 0, node.start_byte) + 1
        if node.type == "comment" and node.start_byte >= floor and not data[line_start:node.start_byte].strip() \
                and previous_end <= line_start:
            return node.start_byte
        previous_end = node.end_byte
    return first_declaration
