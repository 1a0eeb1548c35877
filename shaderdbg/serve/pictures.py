"""The page's pictures: a component in false colour (on its own scale or a shared one), the frame's
colour, the colour bar, and PNGs as data URLs."""

from __future__ import annotations

import base64
import io

import numpy as np

from ..report.heatmap import colormap
from ..types import State

#: colours of the pixels without a finite value in the false-colour frame
NAN_RGB, POS_INF_RGB, NEG_INF_RGB, NO_VALUE_RGB = (255, 0, 255), (255, 255, 255), (0, 0, 0), (48, 48, 48)


def false_colour(v: np.ndarray, states: np.ndarray, bounds: tuple | None = None,
                 ran: np.ndarray | None = None) -> tuple[np.ndarray, float | None, float | None]:
    """One component as a viridis picture (top row first), over its finite range where the probe ran.

    Args:
        v: (H, W) the values; states: (H, W) their State codes.
        bounds: (lo, hi) a shared scale (values outside it are clamped); None: v's own finite range.
        ran: (H, W) where v has a value (default: where the probe ran).

    Returns:
        (RGB uint8 (H, W, 3), lo, hi); lo and hi are None when no pixel has a finite value.
    """
    ran = ((states == State.OK) | (states == State.DISCARDED)) if ran is None else ran
    finite = ran & np.isfinite(v)
    lo, hi = bounds if bounds is not None else finite_range(v[finite])
    t = np.zeros(v.shape) if lo is None or hi == lo else np.clip((np.where(finite, v, lo) - lo) / (hi - lo), 0, 1)
    rgb = colormap(np.where(finite, t, 0.5 if lo is not None and hi == lo else t)).copy()
    rgb[ran & np.isnan(v)] = NAN_RGB
    rgb[ran & (v == np.inf)] = POS_INF_RGB
    rgb[ran & (v == -np.inf)] = NEG_INF_RGB
    rgb[~ran] = NO_VALUE_RGB
    return rgb[::-1], lo, hi


def actual_colour(values: np.ndarray, states: np.ndarray) -> np.ndarray:
    """The output as the screen would show it: RGB clamped to [0, 1] (a scalar as grey), top row first."""
    v = np.nan_to_num(values.astype(np.float64), nan=0.0, posinf=1.0, neginf=0.0)
    rgb = np.repeat(v[..., :1], 3, axis=2) if v.shape[2] < 3 else v[..., :3]
    rgb = np.rint(np.clip(rgb, 0.0, 1.0) * 255).astype(np.uint8)
    rgb[states != State.OK] = 0
    return rgb[::-1]


def colour_bar(height: int = 128, width: int = 12) -> np.ndarray:
    """The false-colour scale, the maximum at the top."""
    return np.ascontiguousarray(np.broadcast_to(colormap(np.linspace(1.0, 0.0, height))[:, None, :],
                                                (height, width, 3)))


def png_data_url(rgb: np.ndarray) -> str:
    from PIL import Image
    out = io.BytesIO()
    Image.fromarray(np.ascontiguousarray(rgb), "RGBA" if rgb.shape[-1] == 4 else "RGB").save(out, format="PNG")
    return "data:image/png;base64," + base64.b64encode(out.getvalue()).decode()




def finite_range(v: np.ndarray) -> tuple[float | None, float | None]:
    """The least and greatest finite value of `v` (None, None when it has none)."""
    v = v[np.isfinite(v)]
    return (float(v.min()), float(v.max())) if v.size else (None, None)
