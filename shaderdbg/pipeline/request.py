"""What a call asks for, checked: a scene file under the given options, the frame's size, the pixels."""

from __future__ import annotations

from .. import render
from ..errors import UsageError
from ..scene.file import load_scene
from ..scene.spec import SceneSpec, parse_points, parse_size
from .shader import Shader


def with_scene_file(scene, shader, vert, mesh, detail, vertices, size, given: SceneSpec):
    """What a scene file gives, under what was given here (which wins)."""
    sf = load_scene(scene)
    return (shader or sf.shader, vert or sf.vert, mesh or sf.mesh, detail if detail is not None else sf.detail,
            {**sf.vertices, **(vertices or {})}, size or (sf.spec.size if sf.sized else None),
            given.merged_over(sf.spec))


def frame_size(size, sh: Shader) -> tuple[int, int]:
    if size is None:
        return sh.default_scene.size
    if isinstance(size, str):
        return parse_size(size)
    w, h = size
    return parse_size(f"{w}x{h}")


def pixel_regions(at, size) -> list[render.Region] | None:
    if at is None:
        return None
    w, h = size
    out = []
    for x, y in parse_points(at):
        if not (0 <= x < w and 0 <= y < h):
            raise UsageError(f"pixel ({x}, {y}) is outside the {w}x{h} frame.")
        out.append(render.Region(x, y, 1, 1))
    return out
