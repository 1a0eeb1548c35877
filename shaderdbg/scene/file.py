"""A scene written down once (TOML): shaders, geometry, inputs, uniforms, textures; every key optional.

    shader = "lit.frag"            # paths are relative to the scene file
    vert = "lit.vert"
    mesh = "sphere"                # triangle, quad, plane, cube, sphere
    detail = 24
    size = "128x128"
    [set]
    u_light_dir = "0, 0, 1"
    [vary]
    a_color = "1,0,0 : 0,0,1"
    [textures]
    u_tex = "brick.png"
    [vertices]                     # explicit per-vertex values
    a_color = ["1,0,0", "0,1,0", "0,0,1"]
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from .. import resources
from ..errors import BadValue
from .spec import SceneSpec, parse_size

_TABLES = ("set", "vary", "vary_y", "textures", "vertices")
_STRINGS = ("shader", "vert", "mesh", "size")


@dataclass
class SceneFile:
    """The contents of a scene file, paths resolved against its folder."""

    spec: SceneSpec
    shader: str | None = None
    vert: str | None = None
    mesh: str | None = None
    detail: int | None = None
    vertices: dict = field(default_factory=dict)
    sized: bool = False     # whether the file gave a size


def parse_scene(text: str, origin: str = "<scene>", base: Path | None = None) -> SceneFile:
    """Read a scene from TOML text.

    Args:
        text: the TOML.
        origin: the file's name, for messages.
        base: the folder that relative paths start from.

    Raises:
        BadValue: invalid TOML, an unknown key, or a key of the wrong kind (named).
    """
    try:     # imported here: most runs read no scene file, and a cold CLI start counts
        import tomllib
    except ModuleNotFoundError:  # Python 3.10
        import tomli as tomllib
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise BadValue(f"{origin}: not valid TOML: {e}") from None
    known = set(_TABLES) | set(_STRINGS) | {"detail"}
    for key in data:
        if key not in known:
            raise BadValue(f"{origin}: unknown key '{key}' (known: {', '.join(sorted(known))}).")
    for key in _TABLES:
        if key in data and not isinstance(data[key], dict):
            raise BadValue(f"{origin}: '{key}' must be a table ([{key}] with NAME = VALUE lines).")
    for key in _STRINGS:
        if key in data and not isinstance(data[key], str):
            raise BadValue(f"{origin}: '{key}' must be a string.")
    if "detail" in data and (not isinstance(data["detail"], int) or isinstance(data["detail"], bool)):
        raise BadValue(f"{origin}: 'detail' must be an integer.")
    base = base or Path(".")

    def path(p: str) -> str:
        return str(p) if Path(p).is_absolute() else str(base / p)
    try:
        size = parse_size(data["size"]) if "size" in data else SceneSpec().size
    except BadValue as e:
        raise BadValue(f"{origin}: 'size': {e.message}") from None
    spec = SceneSpec(dict(data.get("set", {})), dict(data.get("vary", {})), dict(data.get("vary_y", {})),
                     {k: path(v) for k, v in data.get("textures", {}).items()}, size)
    return SceneFile(spec, path(data["shader"]) if "shader" in data else None,
                     path(data["vert"]) if "vert" in data else None, data.get("mesh"), data.get("detail"),
                     dict(data.get("vertices", {})), "size" in data)


def load_scene(file) -> SceneFile:
    """Read a scene file, or a bundled shader's default scene by the shader's name.

    A bundled scene without a ``shader`` key names its own shader, so that
    ``--scene blinn_phong`` alone inspects blinn_phong, and beside ``--shader my_copy.frag``
    drives the copy as the original is driven.

    Raises:
        BadValue: missing or unreadable file, or bad contents (see ``parse_scene``).
    """
    p = Path(file)
    if not p.is_file():
        bundled = _bundled_scene(str(file))
        if bundled is not None:
            return bundled
        raise BadValue(f"scene file '{file}' does not exist (nor is it a bundled shader's name).")
    try:
        text = p.read_text()
    except (OSError, UnicodeDecodeError) as e:
        raise BadValue(f"cannot read scene file '{file}': {e}") from None
    return parse_scene(text, str(file), p.parent)


def beside(shader) -> Path | None:
    """The scene file beside a shader file: ``NAME.toml`` next to ``NAME.frag`` (as ``shaderdbg new`` lays
    a copy out), used where no scene is given.

    Args:
        shader: the shader as named: a path (a bundled shader's name has its own scene already).

    Returns:
        The scene file's path, or None where the shader is no file or has no scene beside it.
    """
    p = Path(str(shader))
    if p.suffix == ".toml" or not p.is_file():
        return None
    scene = p.with_suffix(".toml")
    return scene if scene.is_file() else None


def _bundled_scene(name: str) -> SceneFile | None:
    shaders = resources.bundled_shaders()
    text = resources.bundled_text(f"{name}.toml") if name in shaders else None
    if text is None:
        return None
    sf = parse_scene(text, f"{name}.toml", resources.bundled_folder())
    if sf.shader is None:
        sf.shader = name
    return sf
