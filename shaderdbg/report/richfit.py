"""Rich tables at any terminal width: the columns a reader must copy are never cut, the rest fold."""

from __future__ import annotations


def keep_whole(table, *headers: str):
    """Fit `table` to a narrow terminal without an ellipsis anywhere.

    The columns named in `headers` (names to type, verdicts) keep their widest cell on one
    line; every other column folds its cells (its header between words) onto more lines
    instead of cutting them.

    Args:
        table: a ``rich.table.Table`` with its rows added.
        headers: the headers of the columns to keep whole.

    Returns:
        The table.
    """
    from rich.cells import cell_len
    for column in table.columns:
        if str(column.header) in headers:
            cells = [str(column.header), *(str(c) for c in column.cells)]
            column.min_width = max(cell_len(line) for c in cells for line in c.splitlines() or [""])
            column.no_wrap = True
        else:
            # a header breaks between its words, never inside one
            column.min_width = max(cell_len(word) for word in str(column.header).split() or [""])
            column.no_wrap = False
        column.overflow = "fold"
    return table
