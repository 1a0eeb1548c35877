"""Rich tables at any width: every column stays (wrapped, never dropped or cut), the ones to copy kept whole first."""

from __future__ import annotations

#: the narrowest a column is made, when even its longest word does not fit
FLOOR = 3


class Fitted:
    """A table laid out for the width it is rendered at (``options.max_width``, so COLUMNS, not the terminal).

    At its natural width the table is printed as it is. Narrower, the columns are given fixed widths that
    add up to the width: first the columns not kept whole wrap (between words, widest first, then inside
    words), and only then the kept ones. No column is ever narrower than ``FLOOR`` characters (or its own
    content), so none disappears, and nothing is cut with an ellipsis.
    """

    def __init__(self, table, keep: tuple[str, ...]):
        self.table = table
        self.keep = keep

    def fit(self, console, options) -> None:
        """Set the columns' widths for ``options.max_width``."""
        table = self.table
        for column in table.columns:
            column.width = None
            column.min_width = None
            column.max_width = None
            column.overflow = "fold"
            column.no_wrap = False
        ranges = [table._measure_column(console, options, c) for c in table.columns]
        pads = [table._get_padding_width(c._index) for c in table.columns]
        natural = [r.maximum for r in ranges]
        room = options.max_width - table._extra_width
        if sum(natural) <= room:
            for column in table.columns:
                column.no_wrap = str(column.header) in self.keep
            return
        widths = list(natural)
        kept = [str(c.header) in self.keep for c in table.columns]
        words = [max(r.minimum, pad + 1) for r, pad in zip(ranges, pads)]
        floors = [min(n, pad + FLOOR) for n, pad in zip(natural, pads)]
        stages = ([n if k else w for w, k, n in zip(words, kept, natural)],     # the others wrap between words
                  [n if k else f for f, k, n in zip(floors, kept, natural)],    # then inside them
                  [w if k else f for w, f, k in zip(words, floors, kept)],      # then the kept ones wrap
                  floors)
        for stage in stages:
            # the widest column that may still give a character gives one, until the table fits
            while sum(widths) > room:
                slack = [w - lo for w, lo in zip(widths, stage)]
                i = max(range(len(widths)), key=lambda j: (slack[j] > 0, widths[j] - pads[j]))
                if slack[i] <= 0:
                    break
                widths[i] -= 1
        for column, width, pad in zip(table.columns, widths, pads):
            column.width = max(width - pad, 1)

    def __rich_console__(self, console, options):
        self.fit(console, options)
        yield self.table

    def __rich_measure__(self, console, options):
        from rich.measure import Measurement
        self.fit(console, options)
        return Measurement.get(console, options, self.table)


def keep_whole(table, *headers: str) -> Fitted:
    """`table`, fitted to the width it is printed at without dropping or cutting a column.

    The columns named in `headers` (names to type, verdicts) keep their widest cell on one line as long as
    the others can wrap to make room; every column wraps before any is folded inside a word.

    Args:
        table: a ``rich.table.Table`` with its rows added.
        headers: the headers of the columns to keep whole.

    Returns:
        A renderable that lays `table` out when printed.
    """
    return Fitted(table, headers)
