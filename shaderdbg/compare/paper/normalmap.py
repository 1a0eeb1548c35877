"""Normal maps on paper: normals to colours and back (the lab's r = (x + 1)/2), and a normal map from a height map.

Arrays are (H, W, …) with row 0 the texture's bottom row (t = 0), as GL stores
textures and as ``scene.load_image`` returns them; ``save_png`` writes them the
right way up.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

#: the colour of the straight-up tangent-space normal (0, 0, 1): why normal maps are blue
UP = (0.5, 0.5, 1.0)


def encode(normals: np.ndarray) -> np.ndarray:
    """Normals in [-1, 1] to colours in [0, 1]: r = (x + 1)/2, g = (y + 1)/2, b = (z + 1)/2.

    Args:
        normals: (..., 3).

    Returns:
        float64 colours (..., 3).
    """
    return (np.asarray(normals, np.float64) + 1.0) / 2.0


def decode(colours: np.ndarray) -> np.ndarray:
    """Colours in [0, 1] back to normals: (c − 0.5)·2, the expansion the bump shaders do.

    Args:
        colours: (..., 3) in [0, 1] (an RGBA8 texel is c/255).

    Returns:
        float64 normals (..., 3), not renormalised (8 bits do not keep unit length).
    """
    return (np.asarray(colours, np.float64) - 0.5) * 2.0


def slopes(height: np.ndarray, scale: float) -> tuple[np.ndarray, np.ndarray]:
    """Central differences of a height map, one texel either side, wrapping (as GL's repeat does).

    Args:
        height: (H, W) heights in [0, 1], row 0 at the bottom.
        scale: how steep a height step of 1 is.

    Returns:
        (dh/ds, dh/dt) · scale, each (H, W): the right minus the left neighbour, the upper
        minus the lower one.
    """
    h = np.asarray(height, np.float64)
    ds = (np.roll(h, -1, axis=1) - np.roll(h, 1, axis=1)) * scale
    dt = (np.roll(h, -1, axis=0) - np.roll(h, 1, axis=0)) * scale
    return ds, dt


def from_height(height: np.ndarray, scale: float) -> np.ndarray:
    """Tangent-space normals of a height map: normalize((−dh/ds, −dh/dt, 1)), as bump_height.frag does.

    Args:
        height: (H, W) in [0, 1], row 0 at the bottom.
        scale: how steep a height step of 1 is.

    Returns:
        (H, W, 3) unit normals.
    """
    ds, dt = slopes(height, scale)
    n = np.stack([-ds, -dt, np.ones_like(ds)], axis=-1)
    return n / np.linalg.norm(n, axis=-1, keepdims=True)


def to_rgba8(colours: np.ndarray, alpha: float = 1.0) -> np.ndarray:
    """Colours in [0, 1] (…, 1 or 3) to RGBA8 texels (…, 4), rounded to the nearest step; gray fills r, g, b."""
    c = np.asarray(colours, np.float64)
    c = np.repeat(c, 3, axis=-1) if c.shape[-1] == 1 else c
    rgba = np.concatenate([c, np.full(c.shape[:-1] + (1,), alpha)], axis=-1)
    return np.clip(np.rint(rgba * 255), 0, 255).astype(np.uint8)


def save_png(pixels: np.ndarray, path: str | Path) -> Path:
    """Write RGBA8 texels (row 0 at the bottom) to a PNG, top row first as image files are."""
    from PIL import Image
    path = Path(path)
    Image.fromarray(np.ascontiguousarray(pixels[::-1]), "RGBA").save(path, optimize=True)
    return path
