"""A heatmap's panels as RGB pixels: viridis for values, fixed colours for NaN, Inf and the states,
the colour itself (striped where clamped), categories, and frames round marked pixels."""

from __future__ import annotations

import numpy as np

from ..types import State

# Viridis sampled at t = 0, 1/8, ..., 1 (matplotlib's values); linear interpolation
# between these nine anchors stays within a few RGB levels of the full 256-entry table.
VIRIDIS_ANCHORS = np.array(
    [
        (68, 1, 84), (71, 44, 122), (59, 81, 139), (44, 113, 142), (33, 145, 140),
        (40, 174, 128), (94, 201, 98), (173, 220, 48), (253, 231, 37),
    ],
    dtype=np.float64,
)

# Special colours are achromatic or magenta, so none can be read as a viridis value.
NAN_RGB = (255, 0, 255)
POS_INF_RGB = (255, 255, 255)
NEG_INF_RGB = (0, 0, 0)
UNREACHED_RGB = (128, 128, 128)
NOT_RENDERED_RGB = (42, 48, 60)
DISCARD_GREY = (192, 192, 192)  # checker cells laid over a discarded pixel's own colour
NO_VALUE_RGB = (150, 150, 150)  # under the checker of a pixel discarded before any value was captured
STRIPE_LIGHT, STRIPE_DARK = (255, 255, 255), (0, 0, 0)   # stripes over a colour clamped to 0..1
MARK_RGB = (230, 20, 20)        # the frame of a marked (failing) pixel

def colormap(t: np.ndarray) -> np.ndarray:
    """Map normalised values to viridis colours.

    Args:
        t: array of floats in [0, 1] (values outside are clamped).

    Returns:
        uint8 array of shape ``t.shape + (3,)``; t=0 and t=1 give the exact end anchors.
    """
    t = np.clip(np.asarray(t, dtype=np.float64), 0.0, 1.0)
    pos = t * (len(VIRIDIS_ANCHORS) - 1)
    # Clamping the lower index keeps t=1 inside the last segment at frac=1.
    i = np.minimum(np.floor(pos).astype(np.intp), len(VIRIDIS_ANCHORS) - 2)
    frac = (pos - i)[..., None]
    rgb = VIRIDIS_ANCHORS[i] * (1.0 - frac) + VIRIDIS_ANCHORS[i + 1] * frac
    return np.rint(rgb).astype(np.uint8)


def _normalise(v: np.ndarray, lo: float, hi: float) -> np.ndarray:
    # Halving avoids inf spans for ranges near the float64 limits.
    span = hi / 2 - lo / 2
    return (v / 2 - lo / 2) / span


def shown_pixels(st: np.ndarray, captured: np.ndarray | None) -> np.ndarray:
    """The pixels that carry a value: ok, or discarded after the capture ran."""
    discarded = st == State.DISCARDED
    return (st == State.OK) | (discarded if captured is None else discarded & captured)


def panel_pixels(v: np.ndarray, st: np.ndarray, s: int, limits: tuple[float, float] | None = None,
                  captured: np.ndarray | None = None) -> tuple[np.ndarray, float | None, float | None]:
    """Upscaled RGB for one component (already flipped), with its finite range (or `limits`)."""
    shown = shown_pixels(st, captured)
    finite = shown & np.isfinite(v)
    rgb = np.empty(v.shape + (3,), dtype=np.uint8)
    lo = hi = None
    if finite.any():
        lo, hi = limits or (float(v[finite].min()), float(v[finite].max()))
        if lo == hi:
            rgb[finite] = colormap(np.array(0.5))
        else:
            rgb[finite] = colormap(_normalise(v[finite], lo, hi))
    rgb[shown & np.isnan(v)] = NAN_RGB
    rgb[shown & (v == np.inf)] = POS_INF_RGB
    rgb[shown & (v == -np.inf)] = NEG_INF_RGB
    return finish(rgb, st, shown, s), lo, hi


def colour_pixels(values: np.ndarray, st: np.ndarray, s: int,
                   captured: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """The value as the colour itself: (r, g, b) clamped to 0..1, striped where a component was
    clamped (outside 0..1, or not finite). Returns the upscaled RGB and the clamped pixels."""
    shown = shown_pixels(st, captured)
    rgb3 = values[..., :3]
    with np.errstate(invalid="ignore"):
        clamped = shown & (~np.isfinite(rgb3) | (rgb3 < 0) | (rgb3 > 1)).any(-1)
    rgb = np.rint(np.clip(np.nan_to_num(rgb3, nan=0.0), 0.0, 1.0) * 255).astype(np.uint8)
    out = finish(rgb, st, shown, s)
    light, dark = stripes(np.repeat(np.repeat(clamped, s, axis=0), s, axis=1), s)
    out[light], out[dark] = STRIPE_LIGHT, STRIPE_DARK
    return out, clamped


def category_pixels(v: np.ndarray, st: np.ndarray, s: int, categories: dict,
                     captured: np.ndarray | None = None) -> np.ndarray:
    """Upscaled RGB for categorical data: each value its category's colour (others as NaN)."""
    shown = shown_pixels(st, captured)
    rgb = np.empty(v.shape + (3,), dtype=np.uint8)
    rgb[shown] = NAN_RGB
    for value, (_, colour) in categories.items():
        rgb[shown & (v == value)] = colour
    return finish(rgb, st, shown, s)


def finish(rgb: np.ndarray, st: np.ndarray, shown: np.ndarray, s: int) -> np.ndarray:
    """State colours over the values, upscaled s times, discarded pixels chequered."""
    rgb[st == State.UNREACHED] = UNREACHED_RGB
    rgb[st == State.NOT_RENDERED] = NOT_RENDERED_RGB
    rgb[(st == State.DISCARDED) & ~shown] = NO_VALUE_RGB
    out = np.repeat(np.repeat(rgb, s, axis=0), s, axis=1)
    discarded = np.repeat(np.repeat(st == State.DISCARDED, s, axis=0), s, axis=1)
    # Cells of half a source pixel put both colours inside every discarded pixel once s >= 2.
    cell = max(1, s // 2)
    yy, xx = np.indices(out.shape[:2])
    out[discarded & (((yy // cell + xx // cell) % 2) == 1)] = DISCARD_GREY
    return out


def stripes(mask: np.ndarray, s: int) -> tuple[np.ndarray, np.ndarray]:
    """Diagonal stripes inside `mask` (upscaled), light and dark by turns, so that they show on
    any colour."""
    yy, xx = np.indices(mask.shape)
    period = max(4, s)        # thin lines, so that the colour between them reads
    k = (xx + yy) % period
    return mask & (k == 0), mask & (k == period // 2)


def frame_marks(pixels: np.ndarray, marked: np.ndarray, s: int) -> None:
    """Frame each marked source pixel (flipped like the panel) in MARK_RGB; fill it when s < 3."""
    up = np.repeat(np.repeat(marked, s, axis=0), s, axis=1)
    if s >= 3:
        yy, xx = np.indices(up.shape)
        up &= (yy % s == 0) | (yy % s == s - 1) | (xx % s == 0) | (xx % s == s - 1)
    pixels[up] = MARK_RGB
