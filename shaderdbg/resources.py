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


@functools.cache
def bundled_vertex_shaders() -> list[str]:
    """The bundled vertex shaders' names (``gouraud`` for ``gouraud.vert``)."""
    return sorted(Path(f.name).stem for f in resources.files("shaderdbg.shaders").iterdir()
                  if f.name.endswith(".vert"))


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


def load_shader(spec: str | Path, stage: str | None = None) -> tuple[str, str, bool]:
    """Find a shader by path or by bundled name.

    Args:
        spec: a file path, or the name of a bundled shader (``blinn_phong``).
        stage: "vertex": a bundled name means its vertex stage (``gouraud`` is ``gouraud.vert``).

    Returns:
        (display name, source text, whether it is bundled).

    Raises:
        ShaderNotFound: neither a readable file nor a bundled name.
    """
    path = Path(spec)
    bundled = bundled_shaders()
    name = str(spec)
    try:
        is_file, exists = path.is_file(), path.exists()
    except OSError:        # a name too long for the file system, a path through a non-folder
        is_file = exists = False
    if is_file:
        try:
            text = path.read_text()
        except (OSError, UnicodeDecodeError) as e:
            raise ShaderNotFound(f"cannot read shader file '{spec}': {e}") from None
        if not text.strip():
            raise ShaderNotFound(f"shader file '{spec}' is empty.")
        return str(spec), text, False
    if stage == "vertex" and not exists:
        stem = name[: -len(".vert")] if name.endswith(".vert") else name
        text = bundled_text(f"{stem}.vert") if "/" not in stem and stem else None
        if text is not None:
            return f"{stem}.vert", text, True
        if stem in bundled:
            raise ShaderNotFound(f"the bundled shader '{stem}' has no vertex stage (no {stem}.vert); "
                                 f"bundled vertex shaders: {', '.join(bundled_vertex_shaders())}.")
    if exists and name not in bundled:
        what = "a folder" if path.is_dir() else "a device or other special file"
        raise ShaderNotFound(f"'{spec}' is not a shader file: it is {what}.")
    if name in bundled:
        return name, bundled_text(bundled[name]), True
    if path.suffix in SHADER_SUFFIXES or "/" in name:
        raise ShaderNotFound(f"shader file '{spec}' does not exist.")
    near = close_matches(name, list(bundled))
    hint = f" Did you mean {', '.join(near)}?" if near else ""
    raise ShaderNotFound(f"'{spec}' is neither a shader file nor a bundled shader "
                         f"({', '.join(sorted(bundled))}).{hint}")
