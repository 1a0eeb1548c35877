"""Render captured per-pixel values as labelled false-colour heatmap images."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Sequence

import numpy as np
from PIL import Image, ImageDraw, ImageFont

from ..types import State
from .panels import (  # noqa: F401
    DISCARD_GREY,
    MARK_RGB,
    NAN_RGB,
    NEG_INF_RGB,
    NO_VALUE_RGB,
    NOT_RENDERED_RGB,
    POS_INF_RGB,
    STRIPE_DARK,
    STRIPE_LIGHT,
    UNREACHED_RGB,
    VIRIDIS_ANCHORS,
    category_pixels,
    colormap,
    colour_pixels,
    frame_marks,
    panel_pixels,
    shown_pixels,
    stripes,
)

BACKGROUND = (232, 232, 232)
TEXT_RGB = (20, 20, 20)
FRAME_RGB = (90, 90, 90)

MARGIN = 12
GAP_X = 24
GAP_Y = 14
BAR_GAP = 8
BAR_W = 14
BAR_MIN_H = 72  # room for three tick labels even when the frame is only a few rows tall
TICK_LEN = 4
TARGET_PANEL_W = 256
MAX_UPSCALED = 1024  # keep tall, narrow frames from growing without bound
NO_UPSCALE_FROM = 512

_MATRIX_SHAPES = {4: (2, 2), 6: (2, 3), 8: (2, 4), 9: (3, 3), 12: (3, 4), 16: (4, 4)}


def default_component_names(count: int) -> list[str]:
    """Name the components of a captured variable.

    Args:
        count: number of components C.

    Returns:
        ``x y z w`` for C <= 4; ``[col][row]`` in GLSL's column-major order for
        matrix sizes 6, 8, 9, 12, 16 (non-square sizes are read as matCxR with
        fewer columns, e.g. 6 -> mat2x3); ``[k]`` otherwise.
    """
    if count <= 4:
        return list("xyzw"[:count])
    if count in _MATRIX_SHAPES:
        cols, rows = _MATRIX_SHAPES[count]
        return [f"[{k // rows}][{k % rows}]" for k in range(count)]
    return [f"[{k}]" for k in range(count)]


def _grid_cells(count: int, matrix: bool) -> tuple[list[tuple[int, int]], int, int]:
    """(row, col) of each component, plus the grid's column and row counts."""
    if matrix:
        # Lay matrices out as written on paper: grid row = matrix row, so m[c][r] sits at (r, c).
        cols, rows = _MATRIX_SHAPES[count]
        return [(k % rows, k // rows) for k in range(count)], cols, rows
    ncols = min(count, 4)
    return [(k // ncols, k % ncols) for k in range(count)], ncols, math.ceil(count / ncols)


def _auto_scale(h: int, w: int) -> int:
    if max(h, w) >= NO_UPSCALE_FROM:
        return 1
    return max(1, min(math.ceil(TARGET_PANEL_W / w), MAX_UPSCALED // max(h, w)))


def _font(size: int) -> ImageFont.ImageFont | ImageFont.FreeTypeFont:
    try:
        return ImageFont.load_default(size=size)
    except (TypeError, OSError, ImportError):  # Pillow < 10.1 or built without FreeType
        return ImageFont.load_default()


def _tick_labels(lo: float, hi: float) -> list[str]:
    """Labels for max, mid, min; adds digits until distinct values read distinctly."""
    mid = lo / 2 + hi / 2  # halves first so extreme ranges cannot overflow
    for digits in range(6, 18):
        labels = [f"{v:.{digits}g}" for v in (hi, mid, lo)]
        if len(set(labels)) == 3:
            break
    return labels  # 17 digits round-trip any float64, so the loop always ends distinct or exact


def _text_w(font, text: str) -> int:
    left, _, right, _ = font.getbbox(text)
    return right - left


def _line_h(font) -> int:
    _, top, _, bottom = font.getbbox("Ag[]|")
    return bottom - top


def _draw_text(draw: ImageDraw.ImageDraw, xy: tuple[float, float], text: str, font) -> None:
    # Offsetting by the ink box puts the text's visible top-left exactly at xy, for any font.
    left, top, _, _ = font.getbbox("Ag[]|")
    draw.text((xy[0] - left, xy[1] - top), text, fill=TEXT_RGB, font=font)


def _swatch(kind, size: int) -> Image.Image:
    """A legend swatch: a state or special value by name, or an RGB tuple (a category)."""
    if isinstance(kind, tuple):
        return Image.new("RGB", (size, size), kind)
    colours = {"nan": NAN_RGB, "+inf": POS_INF_RGB, "-inf": NEG_INF_RGB,
               "unreached": UNREACHED_RGB, "not_rendered": NOT_RENDERED_RGB, "marked": MARK_RGB}
    yy, xx = np.indices((size, size))
    if kind in ("discarded", "discarded_empty"):
        # Checker over a sample viridis colour: "hatched over whatever value it had" (or over grey: none).
        under = colormap(np.array(0.5)) if kind == "discarded" else np.array(NO_VALUE_RGB, np.uint8)
        sw = np.where((((yy // 3 + xx // 3) % 2) == 1)[..., None], np.array(DISCARD_GREY, np.uint8), under)
        return Image.fromarray(sw.astype(np.uint8), "RGB")
    if kind == "clamped":
        sw = np.broadcast_to(np.array((200, 120, 40), np.uint8), (size, size, 3)).copy()
        light, dark = stripes(np.ones((size, size), bool), 6)
        sw[light], sw[dark] = STRIPE_LIGHT, STRIPE_DARK
        return Image.fromarray(sw, "RGB")
    return Image.new("RGB", (size, size), colours[kind])


def _limits_of(limits, count: int) -> list:
    """One (lo, hi) or None per component, from one pair for all or a list."""
    if limits is None or (len(limits) == 2 and all(isinstance(v, (int, float)) for v in limits)):
        return [limits] * count
    limits = list(limits)
    if len(limits) != count:
        raise ValueError(f"{len(limits)} limits for {count} components")
    return limits


def _rotated_text(text: str, font) -> Image.Image:
    """`text` turned a quarter left (reading bottom to top), on the background."""
    w, h = _text_w(font, text) + 2, _line_h(font) + 2
    im = Image.new("RGB", (w, h), BACKGROUND)
    _draw_text(ImageDraw.Draw(im), (1, 1), text, font)
    return im.rotate(90, expand=True)


def heatmap(
    values: np.ndarray,
    states: np.ndarray,
    *,
    title: str = "",
    component_names: Sequence[str] | None = None,
    scale: int | None = None,
    limits=None,
    captured: np.ndarray | None = None,
    colour: bool = False,
    axes: tuple[str | None, str | None] = (None, None),
    categories: dict | None = None,
    marked: np.ndarray | None = None,
    columns: int | None = None,
    notes: Sequence[str] = (),
) -> Image.Image:
    """Draw one false-colour panel per component, with colour bars and a legend.

    Args:
        values: float array (H, W, C), or (H, W) for a scalar; row 0 is GL's bottom row.
        states: int array (H, W) of ``State`` codes.
        title: text drawn at the top.
        component_names: one label per component; defaults to ``default_component_names(C)``.
            With the default names, matrices are laid out as written (grid row = matrix row).
        scale: integer nearest-neighbour upscale; by default small frames grow to about
            256 px per panel and frames of 512 px or more stay 1:1.
        limits: (lo, hi) of every panel's colour scale, or a list of one (lo, hi) or None per
            component; default each panel's own finite range.
        captured: bool (H, W), whether a value was captured; a discarded pixel without one is
            drawn as "discarded before any value" (never as NaN). Default: every pixel was.
        colour: with 3 or 4 components, a first panel shows the value as the colour itself
            (r, g, b clamped to 0..1, striped where a component was clamped; alpha not drawn).
        axes: what x and y sweep, written under and beside every panel (None: nothing).
        categories: value -> (label, RGB): every panel is categorical, with a legend instead
            of colour bars (a value of no category is drawn as NaN).
        marked: bool (H, W) or (H, W, C): pixels framed in red (per component with C).
        columns: panels per row (default at most 4; the colour panel counts).
        notes: lines under the caption.

    Returns:
        An RGB image. ``image.info["panels"]`` holds each component's panel box
        ``(left, top, right, bottom)`` (right/bottom exclusive; the colour panel's last) and
        ``image.info["scale"]`` the scale used, so callers can map image pixels back to GL pixels.
    """
    values = np.asarray(values)
    if values.ndim == 2:
        values = values[..., None]
    states = np.asarray(states)
    if values.ndim != 3 or values.shape[2] < 1 or states.shape != values.shape[:2]:
        raise ValueError(f"values {values.shape} must be (H, W, C) and states {states.shape} (H, W)")
    h, w, count = values.shape
    if h == 0 or w == 0:
        raise ValueError("empty frame")
    unknown = ~np.isin(states, [int(s) for s in State])
    if unknown.any():
        raise ValueError(f"unknown state codes: {sorted(set(np.unique(states[unknown]).tolist()))}")
    matrix = component_names is None and count > 4 and count in _MATRIX_SHAPES
    names = list(component_names) if component_names is not None else default_component_names(count)
    if len(names) != count:
        raise ValueError(f"{len(names)} component names for {count} components")
    s = _auto_scale(h, w) if scale is None else int(scale)
    if s < 1:
        raise ValueError("scale must be >= 1")
    limits = _limits_of(limits, count)

    # GL window coordinates start at the bottom-left; images start at the top-left.
    values = values[::-1].astype(np.float64)
    states = states[::-1]
    if captured is not None:
        captured = np.asarray(captured, dtype=bool)[::-1]
    if marked is not None:
        marked = np.asarray(marked, dtype=bool)[::-1]
        marked = np.broadcast_to(marked[..., None] if marked.ndim == 2 else marked, values.shape)

    title_font, label_font, tick_font, legend_font = _font(18), _font(14), _font(12), _font(13)
    panels = []
    for k in range(count):
        if categories is not None:
            pixels, lo, hi, ticks = category_pixels(values[..., k], states, s, categories, captured), None, None, []
        else:
            pixels, lo, hi = panel_pixels(values[..., k], states, s, limits[k], captured)
            ticks = (["no finite", "values"] if lo is None else [f"{lo:.6g}"] if lo == hi else _tick_labels(lo, hi))
        if marked is not None:
            frame_marks(pixels, marked[..., k], s)
        panels.append((names[k], pixels, lo, hi, ticks))
    clamped = None
    if colour and count in (3, 4):
        pixels, clamped = colour_pixels(values, states, s, captured)
        panels.insert(0, ("colour (0..1)" + (", alpha not drawn" if count == 4 else ""), pixels, None, None, []))
    shown_count = len(panels)

    xlabel, ylabel = axes
    pw, ph = w * s, h * s
    tick_w = max([_text_w(tick_font, t) for p in panels for t in p[4]] + [0])
    label_h, tick_h = _line_h(label_font), _line_h(tick_font)
    bar_h = max(ph, BAR_MIN_H)
    y_room = tick_h + 6 if ylabel else 0
    bar_room = 0 if categories is not None else BAR_GAP + BAR_W + TICK_LEN + 3 + tick_w
    cell_w = max(y_room + pw + bar_room, max(_text_w(label_font, p[0]) for p in panels),
                 y_room + (_text_w(tick_font, xlabel) if xlabel else 0))
    cell_h = label_h + 5 + (bar_h if categories is None else ph) + (tick_h + 6 if xlabel else 0)
    if matrix:
        cells, ncols, nrows = _grid_cells(count, True)
    else:
        ncols = columns or min(shown_count, 4 + (clamped is not None))   # a vec4 and its colour: one row
        cells, nrows = [(k // ncols, k % ncols) for k in range(shown_count)], math.ceil(shown_count / ncols)
    grid_w = ncols * cell_w + (ncols - 1) * GAP_X
    grid_h = nrows * cell_h + (nrows - 1) * GAP_Y

    caption = f"{w}x{h} px shown at {s}x; GL pixel (0,0) is bottom-left"
    header = [(title, title_font)] if title else []
    header.append((caption, tick_font))
    header += [(note, tick_font) for note in notes]
    header_h = sum(_line_h(f) + 6 for _, f in header) + 4

    # Legend lists only what occurs: state counts are pixels, value counts are pixel-components.
    shown = shown_pixels(states, captured)
    items = []
    if categories is not None:
        items += [(rgb, label) for label, rgb in categories.values()]
    for kind, label, test in (("nan", "NaN", np.isnan), ("+inf", "+Inf", lambda a: a == np.inf),
                              ("-inf", "-Inf", lambda a: a == -np.inf)):
        per = [int(np.count_nonzero(shown & test(values[..., k]))) for k in range(count)]
        if sum(per) and categories is None:
            text = f"{label} {sum(per)}"
            if count > 1:
                text += " (" + ", ".join(f"{n}: {c}" for n, c in zip(names, per) if c) + ")"
            items.append((kind, text))
    if clamped is not None and clamped.any():
        items.append(("clamped", f"clamped to 0..1 in the colour {int(np.count_nonzero(clamped))} (striped)"))
    if marked is not None and marked.any():
        items.append(("marked", f"failing {int(np.count_nonzero(marked.any(-1)))} (framed)"))
    for kind, state, label in (("discarded", State.DISCARDED, "discarded"),
                               ("unreached", State.UNREACHED, "unreached"),
                               ("not_rendered", State.NOT_RENDERED, "not rendered")):
        n = int(np.count_nonzero(states == state))
        if n:
            note = ""
            if state == State.DISCARDED:
                empty = int(np.count_nonzero((states == state) & ~shown))
                if empty:
                    items.append(("discarded_empty", f"discarded before any value was captured {empty}"))
                n -= empty
                if not n:
                    continue
                note = " (checker over its last value)"
            items.append((kind, f"{label} {n}{note}"))
    sw = _line_h(legend_font) + 4
    legend_w_limit = max(grid_w, 360)
    lines: list[list[tuple]] = []
    x = 0
    for kind, text in items:
        item_w = sw + 6 + _text_w(legend_font, text)
        if not lines or (x > 0 and x + item_w > legend_w_limit):
            lines.append([])
            x = 0
        lines[-1].append((kind, text, x))
        x += item_w + 20
    legend_used_w = max((it[2] + sw + 6 + _text_w(legend_font, it[1]) for ln in lines for it in ln), default=0)
    legend_h = len(lines) * (sw + 6) + (10 if lines else 0)

    width = 2 * MARGIN + max([grid_w, legend_used_w] + [_text_w(f, t) for t, f in header])
    height = 2 * MARGIN + header_h + grid_h + legend_h
    img = Image.new("RGB", (width, height), BACKGROUND)
    draw = ImageDraw.Draw(img)

    y = MARGIN
    for text, font in header:
        _draw_text(draw, (MARGIN, y), text, font)
        y += _line_h(font) + 6
    grid_top = MARGIN + header_h

    boxes = {}
    y_image = _rotated_text(ylabel, tick_font) if ylabel else None
    for k, (name, pixels, lo, hi, ticks) in enumerate(panels):
        r, c = cells[k]
        cx = MARGIN + c * (cell_w + GAP_X)
        cy = grid_top + r * (cell_h + GAP_Y)
        _draw_text(draw, (cx, cy), name, label_font)
        px, py = cx + y_room, cy + label_h + 5
        # Frame sits outside the panel so edge pixels (white +Inf especially) stay visible.
        draw.rectangle((px - 1, py - 1, px + pw, py + ph), outline=FRAME_RGB)
        img.paste(Image.fromarray(pixels, "RGB"), (px, py))
        boxes[k] = (px, py, px + pw, py + ph)
        if xlabel:
            _draw_text(draw, (px, py + ph + 4), xlabel, tick_font)
        if y_image is not None:
            img.paste(y_image, (cx, py + max(0, (ph - y_image.height) // 2)))

        if categories is not None or (lo is None and not ticks):
            continue
        bx = px + pw + BAR_GAP
        tx = bx + BAR_W + TICK_LEN + 3
        if lo is None:
            for i, t in enumerate(ticks):
                _draw_text(draw, (bx, py + i * (tick_h + 3)), t, tick_font)
            continue
        if lo == hi:
            bar = np.broadcast_to(colormap(np.array(0.5)), (bar_h, BAR_W, 3))
            tick_ys = [py + (bar_h - 1) / 2]
        else:
            ramp = colormap(np.linspace(1.0, 0.0, bar_h))  # top of the bar is the maximum
            bar = np.broadcast_to(ramp[:, None, :], (bar_h, BAR_W, 3))
            tick_ys = [py, py + (bar_h - 1) / 2, py + bar_h - 1]
        img.paste(Image.fromarray(np.ascontiguousarray(bar), "RGB"), (bx, py))
        draw.rectangle((bx - 1, py - 1, bx + BAR_W, py + bar_h), outline=FRAME_RGB)
        for ty, t in zip(tick_ys, ticks):
            draw.line((bx + BAR_W, ty, bx + BAR_W + TICK_LEN, ty), fill=FRAME_RGB)
            # Keep end labels inside the bar's height so they never touch the row above or below.
            label_y = min(max(ty - tick_h / 2, py), py + bar_h - tick_h)
            _draw_text(draw, (tx, label_y), t, tick_font)

    ly = grid_top + grid_h + 10
    for line in lines:
        for kind, text, x in line:
            img.paste(_swatch(kind, sw), (MARGIN + x, ly))
            draw.rectangle((MARGIN + x - 1, ly - 1, MARGIN + x + sw, ly + sw), outline=FRAME_RGB)
            _draw_text(draw, (MARGIN + x + sw + 6, ly + (sw - _line_h(legend_font)) / 2), text, legend_font)
        ly += sw + 6

    colour_first = clamped is not None
    img.info["panels"] = [boxes[k + colour_first] for k in range(count)] + ([boxes[0]] if colour_first else [])
    img.info["scale"] = s
    return img


def save_heatmap(path: str | Path, values: np.ndarray, states: np.ndarray, **kw) -> Path:
    """Render ``heatmap(values, states, **kw)`` and write it as a PNG marked as shaderdbg's (``files.save_png``).

    Args:
        path: output file; missing parent folders are created.
        values: as for ``heatmap``.
        states: as for ``heatmap``.
        **kw: ``title``, ``component_names``, ``scale``.

    Returns:
        The path written, as a ``Path``.
    """
    from .files import save_png
    return save_png(heatmap(values, states, **kw), path)
