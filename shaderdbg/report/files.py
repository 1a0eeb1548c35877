"""How reports write numbers and files: floats by their float32 spelling, PNGs marked as ours (never over a user's file)."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from ..errors import UsageError


def format_number(v) -> str:
    """A number as GLSL writes it: floats by their shortest float32 spelling (the value GL holds,
    ``0.9444444``), booleans ``true``/``false``."""
    if isinstance(v, (bool, np.bool_)):
        return "true" if v else "false"
    return str(np.float32(v)) if isinstance(v, (float, np.floating)) else str(v)


PNG_MARK = ("Software", "shaderdbg")


def check_writable(path: str | Path, force: bool = False, option: str = "--image") -> None:
    """Refuse to replace a file that shaderdbg did not write (unless forced).

    Args:
        option: the option that named the file, for the message.

    Raises:
        UsageError: the file exists and is not a shaderdbg PNG, or its folder is missing.
    """
    from PIL import Image  # only where a person reads the output or an image is asked for
    p = Path(path)
    if p.suffix.lower() != ".png":
        raise UsageError(f"{option} '{path}': the image is a PNG; name the file *.png.")
    if p.is_dir():
        raise UsageError(f"{option} '{path}' is a folder; name a file *.png.")
    folder = next((f for f in p.absolute().parents if f.exists()), None)
    if folder is not None and (not folder.is_dir() or not os.access(folder, os.W_OK)
                               or str(folder).startswith(("/proc", "/sys"))):
        raise UsageError(f"{option} '{path}': cannot write in '{folder}'.")
    if not p.exists() or force:
        return
    try:
        with Image.open(p) as im:
            ours = im.info.get(PNG_MARK[0]) == PNG_MARK[1]
    except OSError:
        ours = False
    if not ours:
        raise UsageError(f"'{path}' exists and was not written by shaderdbg; "
                         f"choose another name or pass --force to replace it.")


def save_png(image, path: str | Path) -> Path:
    """Save a Pillow image as a PNG marked "Software: shaderdbg" (see ``check_writable``)."""
    from PIL.PngImagePlugin import PngInfo  # only where a person reads the output or an image is asked for
    meta = PngInfo()
    meta.add_text(*PNG_MARK)
    path = Path(path)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        image.save(path, format="PNG", pnginfo=meta)
    except OSError as e:
        raise UsageError(f"cannot write '{path}': {e.strerror or e}.") from None
    return path
