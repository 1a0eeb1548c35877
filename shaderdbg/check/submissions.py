"""What ``shaderdbg grade`` grades: submissions found in the paths given (a file, a folder of files, a folder
of students' folders), the file each rubric part applies to, and a file's fitness to be read at all.

A folder given holds students' folders (a subfolder with a .frag or .vert in it: one submission each,
named by the folder) and loose .frag files (one submission each). With a rubric, a folder with a .frag
or .vert in it is itself one student's folder (Gradescope's ``/autograder/submission``). Suffixes match in
any case (``UPPER.FRAG``). Everything a folder holds (hidden entries aside: .git, __MACOSX) is accounted
for: a .frag that is no regular file (a FIFO, a link to a device, a dangling link, a link loop) or a folder
that cannot be read is a row with its reason, and what is not graded (a loose .vert, notes, an empty
folder) is said (``Found.skipped``). Nothing but a regular file is ever opened, and no more than
``MAX_BYTES`` of it is read.
"""

from __future__ import annotations

import fnmatch
import os
import stat
from dataclasses import dataclass
from pathlib import Path

from ..errors import UsageError

#: the largest file a submission may hand in, checked before it is read
MAX_BYTES = 1 << 20
_SHADERS = (".frag", ".vert")


@dataclass(frozen=True)
class Submission:
    """One row of a grading: a file given (``folder`` None) or a student's folder.

    Attributes:
        name: the row's label: the file as given, or the folder's name.
        path: the file, or the folder.
        folder: whether `path` is a student's folder.
        problem: why it cannot be graded at all (every part's reason), or None.
    """

    name: str
    path: Path
    folder: bool = False
    problem: str | None = None

    def pick(self, pattern: str, only_part: bool = False) -> tuple[Path | None, str | None]:
        """The file a rubric part's `pattern` (a name or glob) names: (path, None), or (None, why not).

        A file given alone is every part's whose pattern matches its name (the only part's, whatever its name).
        """
        if self.problem is not None:
            return None, self.problem
        if not self.folder:
            if only_part or fnmatch.fnmatch(self.path.name, pattern):
                return self.path, None
            return None, f"not submitted: no file matching '{pattern}'"
        # not only regular files: a FIFO or a dangling link of that name is the part's row, with its reason
        found = sorted(p for p in self.path.glob(pattern) if not p.is_dir()) or \
            sorted(p for p in self.path.glob(_any_case(pattern)) if not p.is_dir())
        if not found:
            return None, f"not submitted: no file matching '{pattern}' in {self.name}/"
        if len(found) > 1:
            names = ", ".join(p.relative_to(self.path).as_posix() for p in found)
            return None, f"{len(found)} files match '{pattern}' ({names}): name one with a rubric's file = \"…\""
        return found[0], None

    def owns(self, path: Path) -> bool:
        """Whether a report written at `path` would land on this submission (its file, or in its folder)."""
        target = path.resolve()
        mine = self.path.resolve()
        return target == mine or (self.folder and target.is_relative_to(mine))


class Found(list):
    """The submissions found (a list of ``Submission``), and what was not graded with the reason.

    Attributes:
        skipped: (the entry as a path, why it is not a submission), in the order found.
    """

    def __init__(self):
        super().__init__()
        self.skipped: list[tuple[str, str]] = []


def find(paths: tuple[str, ...], whole_folder: bool = False) -> Found:
    """The submissions in the paths given, in their order (a folder's entries sorted by name).

    Args:
        whole_folder: a folder with a .frag or .vert in it is one student's (with a rubric), not one per file.

    Returns:
        The submissions, with ``skipped``: each entry of a folder given that is not one, and why.

    Raises:
        UsageError: a path that does not exist, or nothing to grade.
    """
    out = Found()
    for given in paths:
        p = Path(given)
        if p.is_dir():
            entries, why = _entries(p)
            if why is not None:
                out.append(Submission(given, p, folder=True, problem=why))
            elif whole_folder and any(_is_shader(e) for e in entries):
                out.append(Submission(p.resolve().name, p, folder=True))
            else:
                _folder(p, entries, out)
        elif os.path.lexists(p):
            out.append(Submission(given, p, problem=not_a_file(p)))
        else:
            raise UsageError(f"'{given}' is neither a shader file nor a folder.")
    if not out:
        said = "; ".join(f"{name}: {why}" for name, why in out.skipped[:3])
        raise UsageError(f"no .frag files or students' folders to grade in {', '.join(paths)}"
                         + (f" ({said}{'; …' if len(out.skipped) > 3 else ''})." if said else "."))
    return out


def _folder(folder: Path, entries: list[Path], out: Found) -> None:
    """A class folder's entries: a student's folder, a loose .frag (a row, readable or not) or a skip."""
    for e in entries:
        if e.name.startswith((".", "__")):
            continue                       # .git, __MACOSX, editors' files: never a student's
        if e.is_dir():
            inner, why = _entries(e)
            if why is not None:
                out.append(Submission(e.name, e, folder=True, problem=why))
            elif any(_is_shader(f) for f in inner):
                out.append(Submission(e.name, e, folder=True))
            else:
                out.skipped.append((f"{e}/", "no .frag or .vert in it"))
        elif e.suffix.lower() == ".frag":
            out.append(Submission(str(e), e, problem=not_a_file(e)))
        elif e.suffix.lower() == ".vert":
            out.skipped.append((str(e), "a vertex stage alone: put it in a student's folder with its .frag"))
        else:
            out.skipped.append((str(e), "not a .frag or .vert"))


def _entries(folder: Path) -> tuple[list[Path], str | None]:
    """A folder's entries sorted by name, or why it cannot be listed."""
    try:
        return sorted(folder.iterdir(), key=lambda e: e.name), None
    except OSError as e:
        return [], f"{folder.name}/ cannot be read: {e.strerror or e}"


def _is_shader(path: Path) -> bool:
    """A .frag or .vert, in any case, that is a regular file or claims to be one (a link to a FIFO is
    graded as a row with its reason, not passed over)."""
    return path.suffix.lower() in _SHADERS and not path.is_dir()


def _any_case(pattern: str) -> str:
    """A glob that matches `pattern` in any case (letters outside [...] sets become [xX])."""
    out, depth = [], 0
    for c in pattern:
        depth += c == "["
        depth -= c == "]" and depth > 0
        out.append(f"[{c.lower()}{c.upper()}]" if c.isalpha() and depth == 0 and c.lower() != c.upper() else c)
    return "".join(out)


def not_a_file(path: Path) -> str | None:
    """Why `path` is no regular file to read (one line), or None: a missing file, a dangling link, a link loop,
    a FIFO, a socket or a device (never opened: reading a FIFO waits, a device may never end)."""
    try:
        mode = os.stat(path).st_mode
    except OSError as e:
        if os.path.islink(path):
            if e.errno == 40:       # ELOOP
                return f"{path.name} is a symbolic link loop"
            return f"{path.name} is a link to '{os.readlink(path)}', which does not exist"
        return f"{path.name} cannot be read: {e.strerror or e}"
    if stat.S_ISREG(mode):
        return None
    kind = ("a FIFO" if stat.S_ISFIFO(mode) else "a socket" if stat.S_ISSOCK(mode) else
            "a device" if stat.S_ISCHR(mode) or stat.S_ISBLK(mode) else "a folder" if stat.S_ISDIR(mode) else
            "not a regular file")
    if os.path.islink(path):
        return f"{path.name} is a link to {os.path.realpath(path)}, {kind}, not a shader file"
    return f"{path.name} is {kind}, not a shader file"


def unfit(path: Path) -> str | None:
    """Why a submitted file cannot be graded (one line), or None: not a regular file (``not_a_file``), too big
    (checked before reading), empty, binary or not UTF-8 text. At most ``MAX_BYTES`` + 1 bytes are read."""
    why = not_a_file(path)
    if why is not None:
        return why
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK)     # swapped for a FIFO since the stat: never waits
        with os.fdopen(fd, "rb") as f:
            if not stat.S_ISREG(os.fstat(f.fileno()).st_mode):
                return f"{path.name} is not a regular file"
            size = os.fstat(f.fileno()).st_size
            if size > MAX_BYTES:
                return f"{path.name} is {size / (1 << 20):.1f} MiB: a submission's file may be 1 MiB at most"
            data = f.read(MAX_BYTES + 1)
    except OSError as e:
        return f"{path.name} cannot be read: {e.strerror or e}"
    if len(data) > MAX_BYTES:
        return f"{path.name} is over 1 MiB: a submission's file may be 1 MiB at most"
    if not data.strip():
        return f"{path.name} is empty"
    if b"\0" in data:
        return f"{path.name} is a binary file, not GLSL text"
    try:
        data.decode("utf-8")
    except UnicodeDecodeError as e:
        return f"{path.name} is not UTF-8 text (byte 0x{data[e.start]:02x} at offset {e.start})"
    return None


def refuse_reports(reports: dict[str, str | None], subs: list[Submission]) -> None:
    """Refuse a report path (option → path) that is a submission's file or lies in a student's folder.

    Raises:
        UsageError: naming the option and the submission.
    """
    for option, path in reports.items():
        if path is None or path == "-":
            continue
        for s in subs:
            if s.owns(Path(path)):
                raise UsageError(f"{option} {path} would write over {s.name}'s submission: give a path outside "
                                 "the submissions.")
