"""`shaderdbg new`: a copy of a bundled shader to start from, with its scene, vertex stage and textures."""

from __future__ import annotations

import re
import shutil
from pathlib import Path

from .. import resources
from ..errors import ShaderNotFound, UsageError, close_matches
from .file import load_scene


def bundled_files(name: str) -> list[str]:
    """The files a bundled shader runs with, relative to the bundled folder: its fragment stage,
    its default scene, the vertex stage and the textures that scene names.

    Raises:
        ShaderNotFound: no bundled shader of that name (with close matches).
    """
    shaders = resources.bundled_shaders()
    if name not in shaders:
        near = close_matches(name, list(shaders))
        raise ShaderNotFound(f"no bundled shader '{name}' (see shaderdbg shaders)."
                             + (f" Did you mean {', '.join(near)}?" if near else ""))
    root = resources.bundled_folder()
    files = [shaders[name]]
    if resources.bundled_text(f"{name}.toml") is not None:
        sf = load_scene(name)
        files.append(f"{name}.toml")
        named = [p for p in (sf.vert, *sf.spec.textures.values()) if p is not None]
        files += [Path(p).relative_to(root).as_posix() for p in named]
    return list(dict.fromkeys(files))


def copy_bundled(name: str, dest: str | Path) -> list[Path]:
    """Copy a bundled shader's files into `dest` (made if need be), laid out as they are bundled, so
    that the scene's paths hold; a scene that names no shader is given its own (``shader = ...``).

    Args:
        name: a bundled shader's name (``shaderdbg shaders``).
        dest: the folder to copy into.

    Returns:
        The files written.

    Raises:
        UsageError: a file to be written exists already (nothing is written then), `dest`
            is a file, or a file cannot be written (its folder cannot be made).
        ShaderNotFound: no bundled shader of that name.
    """
    files = bundled_files(name)
    dest = Path(dest)
    if dest.exists() and not dest.is_dir():
        raise UsageError(f"'{dest}' is a file; name a folder to copy {name} into.")
    taken = [str(dest / f) for f in files if (dest / f).exists()]
    if taken:
        raise UsageError(f"not copying {name}: already there: {', '.join(taken)} (shaderdbg new never "
                         f"replaces a file; name another folder).")
    root = resources.bundled_folder()
    written = []
    for f in files:
        target = dest / f
        try:
            target.parent.mkdir(parents=True, exist_ok=True)
            if f == f"{name}.toml":
                target.write_text(_own_shader(resources.bundled_text(f), files[0]))
            else:
                shutil.copyfile(root / f, target)
        except OSError as e:
            raise UsageError(f"cannot write '{target}': {e.strerror or e}.") from None
        written.append(target)
    return written


def _own_shader(scene: str, fragment: str) -> str:
    """The scene text with a ``shader`` key naming `fragment`, added before its first table if missing."""
    if re.search(r"^\s*shader\s*=", scene, re.M):
        return scene
    line = f'shader = "{fragment}"\n'
    first_table = re.search(r"^\s*\[", scene, re.M)
    at = first_table.start() if first_table else len(scene)
    return scene[:at] + line + scene[at:]
