"""How reports write numbers and files: floats by their float32 spelling; every report file marked as ours, and
none written over an input of the run or a file that shaderdbg did not write (docs/outputs.md)."""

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


#: how a file says shaderdbg wrote it, per format: only such a file is replaced without --force
PNG_MARK = ("Software", "shaderdbg")                  # a PNG's tEXt chunk
XML_MARK = "<!-- written by shaderdbg -->"            # a comment after the XML declaration
JSON_MARK = ("extra_data", {"written_by": "shaderdbg"})  # a key of the top-level object (Gradescope's free field)
#: a CSV has no comments: its header row is the mark (grade's, bench's)
CSV_HEADERS = ("submission,compiled,passed,steps,score,max_score,first_failure", "encoding,width,height,variable")
#: the most bytes read to tell whether an existing file is one of ours (a JSON document's: the whole of it)
_SNIFF, _JSON_LIMIT = 1 << 16, 64 << 20


def written_by_us(path: str | Path) -> bool:
    """Whether `path` is a regular file that shaderdbg wrote: a PNG with its text chunk, an XML document
    with its comment, a JSON object with its key, a CSV with one of its header rows (never blocks: a FIFO
    or a device is not read).

    Args:
        path: an existing file.

    Returns:
        True for a file with shaderdbg's mark (``PNG_MARK``, ``XML_MARK``, ``JSON_MARK``, ``CSV_HEADERS``).
    """
    p = Path(path)
    try:
        if not p.is_file():
            return False
        with p.open("rb") as f:
            head = f.read(_SNIFF)
            if head.lstrip().startswith(b"{"):      # a JSON object is read whole (a class's results run long)
                head += f.read(_JSON_LIMIT)
            big = bool(f.read(1))
    except OSError:
        return False
    if head.startswith(b"\x89PNG"):
        from PIL import Image  # only where an image is asked for
        try:
            with Image.open(p) as im:
                return im.info.get(PNG_MARK[0]) == PNG_MARK[1]
        except OSError:
            return False
    text = head.decode("utf-8", "replace")
    if text.lstrip().startswith("<?xml"):
        return XML_MARK in text[:512]
    if text.lstrip().startswith("{") and not big:
        import json
        try:
            doc = json.loads(text)
        except ValueError:
            return False
        return isinstance(doc, dict) and doc.get(JSON_MARK[0]) == JSON_MARK[1]
    return text.startswith(CSV_HEADERS)


def mark_xml(document: str) -> str:
    """An XML document with shaderdbg's mark (``XML_MARK``) after its declaration."""
    if document.startswith("<?xml"):
        end = document.index("?>") + 2
        return document[:end] + "\n" + XML_MARK + document[end:]
    return XML_MARK + "\n" + document


def check_output(path: str | Path, option: str, *, force: bool = False,
                 inputs: dict[str, str | Path | None] | None = None, png: bool = False) -> None:
    """Refuse a report path before anything runs: never an input of the run, never a file that shaderdbg
    did not write (unless forced), never a folder or a place that cannot be written.

    Args:
        path: the file an option names.
        option: the option that named it, for the message.
        force: replace an existing file that is not shaderdbg's (never an input).
        inputs: what the run reads, label (``--rubric``, ``the shader``) -> path; None entries are skipped.
        png: the file is a PNG: its name must say so.

    Raises:
        UsageError: one line naming the option and the path.
    """
    p = Path(path)
    if png and p.suffix.lower() != ".png":
        raise UsageError(f"{option} '{path}': the image is a PNG; name the file *.png.")
    if str(path) == "" or p.is_dir():
        raise UsageError(f"{option} '{path}' is a folder; name a file.")
    folder = next((f for f in p.absolute().parents if f.exists()), None)
    if folder is not None and (not folder.is_dir() or not os.access(folder, os.W_OK)
                               or str(folder).startswith(("/proc", "/sys"))):
        raise UsageError(f"{option} '{path}': cannot write in '{folder}'.")
    for label, given in (inputs or {}).items():
        if given is not None and str(given) != "-" and same_file(p, given):
            raise UsageError(f"{option} '{path}' is {label}, read by this run; name another file.")
    if not (p.exists() or p.is_symlink()) or force:
        return
    if not p.is_file():
        raise UsageError(f"{option} '{path}' exists and is not a regular file; name another file "
                         f"(or pass --force).")
    if not written_by_us(p):
        raise UsageError(f"{option} '{path}' exists and was not written by shaderdbg; "
                         f"choose another name or pass --force to replace it.")


def check_outputs(outputs: dict[str, str | Path | None], *, force: bool = False,
                  inputs: dict[str, str | Path | None] | None = None, png: tuple[str, ...] = ()) -> None:
    """Each report path as ``check_output`` refuses it, and no two options naming one file.

    Args:
        outputs: option -> path (None or "-": not asked for, or stdout).
        png: the options whose file is a PNG.

    Raises:
        UsageError: one line naming the option and the path.
    """
    seen: dict[str, str | Path] = {}
    for option, path in outputs.items():
        if path is None or str(path) == "-":
            continue
        twin = next((o for o, q in seen.items() if same_file(path, q)), None)
        if twin is not None:
            raise UsageError(f"{option} '{path}' is the file {twin} writes too; name another file.")
        check_output(path, option, force=force, inputs=inputs, png=option in png)
        seen[option] = path


def same_file(a: str | Path, b: str | Path) -> bool:
    """Whether two paths name one file (through links, `..` and hard links)."""
    a, b = Path(a), Path(b)
    try:
        if a.resolve() == b.resolve():
            return True
        return a.exists() and b.exists() and os.path.samefile(a, b)
    except (OSError, RuntimeError):      # a link loop names no file
        return False


def check_writable(path: str | Path, force: bool = False, option: str = "--image",
                   inputs: dict[str, str | Path | None] | None = None) -> None:
    """A PNG's path, refused as ``check_output`` refuses one (unless forced: a file that shaderdbg did not write).

    Raises:
        UsageError: not a .png name, a folder, an input of the run, or a file that is not shaderdbg's.
    """
    check_output(path, option, force=force, inputs=inputs, png=True)


def write_text(path: str | Path, text: str) -> Path:
    """Write a report's text (its folder made if need be), after ``check_output`` passed it.

    Raises:
        UsageError: the file cannot be written.
    """
    path = Path(path)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)
    except OSError as e:
        raise UsageError(f"cannot write '{path}': {e.strerror or e}.") from None
    return path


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
