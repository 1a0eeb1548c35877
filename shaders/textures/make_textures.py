"""Make the bundled shaders' textures (16x16 PNGs): python shaders/textures/make_textures.py

Each texture is worked out from a small pattern: a brick wall (colour, specular
coefficient, height and the normal map made from it), a grid of domes (height and
normal map) and a ring-shaped mask. The PNGs are committed; tests/test_paper.py
checks that this script still makes exactly them.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from shaderdbg.compare.paper.normalmap import encode, from_height, save_png, to_rgba8

SIZE = 16
HERE = Path(__file__).parent
#: brick colours (sRGB 0..255), one per brick in turn, and the mortar
BRICKS = np.array([(178, 84, 60), (150, 64, 48), (192, 104, 72), (164, 76, 56), (140, 58, 44)]) / 255
MORTAR = np.array((208, 204, 192)) / 255
BRICK_SCALE = 2.0      # normal-map steepness of the brick wall's height steps
DOME_SCALE = 1.5


def brick_layout() -> tuple[np.ndarray, np.ndarray]:
    """(mortar mask, brick number) per texel, row 0 at the bottom: bricks 8x4 with a 1-texel joint."""
    t, s = np.mgrid[0:SIZE, 0:SIZE]
    course = t // 4
    shifted = s + 4 * (course % 2)            # every other course is offset by half a brick
    mortar = (t % 4 == 0) | (shifted % 8 == 0)
    number = course * 3 + shifted // 8
    return mortar, number


def bricks() -> dict[str, np.ndarray]:
    mortar, number = brick_layout()
    colour = np.where(mortar[..., None], MORTAR, BRICKS[number % len(BRICKS)])
    shine = np.where(mortar, 0.05, 0.8)[..., None]
    height = np.where(mortar, 0.0, 1.0)
    return {"bricks.png": to_rgba8(colour), "bricks_specular.png": to_rgba8(shine),
            "bricks_height.png": to_rgba8(height[..., None]),
            "bricks_normal.png": to_rgba8(encode(from_height(height, BRICK_SCALE)))}


def domes() -> dict[str, np.ndarray]:
    """Four round domes (2x2 cells of 8x8 texels), height sqrt(1 − r²) inside radius 3.5 texels."""
    t, s = np.mgrid[0:SIZE, 0:SIZE]
    ds, dt = (s % 8) - 3.5, (t % 8) - 3.5
    r2 = (ds * ds + dt * dt) / 3.5 ** 2
    height = np.sqrt(np.clip(1 - r2, 0, 1))
    return {"domes_height.png": to_rgba8(height[..., None]),
            "domes_normal.png": to_rgba8(encode(from_height(height, DOME_SCALE)))}


def ring_mask() -> dict[str, np.ndarray]:
    """White (kept) in a ring 2.5 to 6.5 texels from the centre, black (discarded) elsewhere."""
    t, s = np.mgrid[0:SIZE, 0:SIZE]
    r = np.hypot(s - 7.5, t - 7.5)
    keep = ((r >= 2.5) & (r <= 6.5)).astype(float)
    return {"mask.png": to_rgba8(keep[..., None])}


def textures() -> dict[str, np.ndarray]:
    """Every bundled texture by file name: RGBA8 (16, 16, 4), row 0 at the bottom."""
    return {**bricks(), **domes(), **ring_mask()}


if __name__ == "__main__":
    for name, pixels in textures().items():
        print(save_png(pixels, HERE / name))
