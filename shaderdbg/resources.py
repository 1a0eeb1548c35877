"""Files that ship inside the package: the capture GLSL and the bundled shaders."""

from __future__ import annotations

import functools
from importlib import resources
from pathlib import Path

from .errors import ShaderNotFound, close_matches

SHADER_SUFFIXES = (".frag", ".vert")


@functools.cache
def glsl(name: str) -> str:
    """The text of `shaderdbg/glsl/<name>.glsl` (read once, then cached)."""
    return resources.files("shaderdbg.glsl").joinpath(f"{name}.glsl").read_text()


@functools.cache
def bundled_shaders() -> dict[str, str]:
    """Bundled shaders by name -> the file of their fragment stage.

    A name is a fragment shader's stem (``blinn_phong.frag``), or a vertex shader's whose
    default scene pairs it with another's fragment stage (``bump_point.vert`` and
    ``bump_point.toml`` saying ``shader = "bump_map.frag"``).
    """
    root = resources.files("shaderdbg.shaders")
    files = {f.name for f in root.iterdir()}
    out = {Path(f).stem: f for f in files if f.endswith(".frag")}
    for f in sorted(files):
        stem = Path(f).stem
        if f.endswith(".vert") and stem not in out and f"{stem}.toml" in files:
            fragment = _paired_fragment(root.joinpath(f"{stem}.toml").read_text())
            if fragment in files:
                out[stem] = fragment
    return out


def _paired_fragment(scene_text: str) -> str | None:
    """The fragment shader a scene file names (its ``shader`` key's file name), if any."""
    try:
        import tomllib
    except ModuleNotFoundError:  # Python 3.10
        import tomli as tomllib
    try:
        shader = tomllib.loads(scene_text).get("shader")
    except tomllib.TOMLDecodeError:
        return None
    return Path(shader).name if isinstance(shader, str) else None


def bundled_folder() -> Path:
    """The folder the bundled shaders are installed in (their scenes' paths start there)."""
    return Path(str(resources.files("shaderdbg.shaders")))


@functools.cache
def bundled_text(filename: str) -> str | None:
    """The text of a bundled file (e.g. a shader's default scene), or None if absent."""
    f = resources.files("shaderdbg.shaders").joinpath(filename)
    return f.read_text() if f.is_file() else None


def load_shader(spec: str | Path) -> tuple[str, str, bool]:
    """Find a shader by path or by bundled name.

    Args:
        spec: a file path, or the name of a bundled shader (``blinn_phong``).

    Returns:
        (display name, source text, whether it is bundled).

    Raises:
        ShaderNotFound: neither a readable file nor a bundled name.
    """
    path = Path(spec)
    if path.is_file():
        try:
            return str(spec), path.read_text(), False
        except (OSError, UnicodeDecodeError) as e:
            raise ShaderNotFound(f"cannot read shader file '{spec}': {e}") from None
    bundled = bundled_shaders()
    name = str(spec)
    if name in bundled:
        return name, bundled_text(bundled[name]), True
    if path.suffix in SHADER_SUFFIXES or "/" in name:
        raise ShaderNotFound(f"shader file '{spec}' does not exist.")
    near = close_matches(name, list(bundled))
    hint = f" Did you mean {', '.join(near)}?" if near else ""
    raise ShaderNotFound(f"'{spec}' is neither a shader file nor a bundled shader "
                         f"({', '.join(sorted(bundled))}).{hint}")
