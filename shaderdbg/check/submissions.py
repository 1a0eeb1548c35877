"""What ``shaderdbg grade`` grades: submissions found in the paths given (a file, a folder of files, a folder
of students' folders), the file each rubric part applies to, and a file's fitness to be read at all.

A folder given holds students' folders (a subfolder with a .frag or .vert in it: one submission each,
named by the folder) and loose .frag files (one submission each). With a rubric, a folder with a .frag
or .vert in it is itself one student's folder (Gradescope's ``/autograder/submission``).
"""

from __future__ import annotations

import fnmatch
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
    """

    name: str
    path: Path
    folder: bool = False

    def pick(self, pattern: str, only_part: bool = False) -> tuple[Path | None, str | None]:
        """The file a rubric part's `pattern` (a name or glob) names: (path, None), or (None, why not).

        A file given alone is every part's whose pattern matches its name (the only part's, whatever its name).
        """
        if not self.folder:
            if only_part or fnmatch.fnmatch(self.path.name, pattern):
                return self.path, None
            return None, f"not submitted: no file matching '{pattern}'"
        found = sorted(p for p in self.path.glob(pattern) if p.is_file())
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


def find(paths: tuple[str, ...], whole_folder: bool = False) -> list[Submission]:
    """The submissions in the paths given, in their order (a folder's entries sorted by name).

    Args:
        whole_folder: a folder with a .frag or .vert in it is one student's (with a rubric), not one per file.

    Raises:
        UsageError: a path that does not exist, or nothing to grade.
    """
    out: list[Submission] = []
    for given in paths:
        p = Path(given)
        if p.is_file():
            out.append(Submission(given, p))
        elif p.is_dir():
            if whole_folder and _holds_shaders(p):
                out.append(Submission(p.resolve().name, p, folder=True))
                continue
            entries = sorted((e for e in p.iterdir() if not e.name.startswith((".", "__"))), key=lambda e: e.name)
            students = [e for e in entries if e.is_dir() and _holds_shaders(e)]
            for e in entries:
                if e in students:
                    out.append(Submission(e.name, e, folder=True))
                elif e.is_file() and e.suffix == ".frag":
                    out.append(Submission(str(e), e))
        else:
            raise UsageError(f"'{given}' is neither a shader file nor a folder.")
    if not out:
        raise UsageError(f"no .frag files or students' folders to grade in {', '.join(paths)}.")
    return out


def _holds_shaders(folder: Path) -> bool:
    return any(f.suffix in _SHADERS and f.is_file() for f in folder.iterdir())


def unfit(path: Path) -> str | None:
    """Why a submitted file cannot be graded (one line), or None: too big (checked before reading), empty,
    binary or not UTF-8 text."""
    try:
        size = path.stat().st_size
        if size > MAX_BYTES:
            return f"{path.name} is {size / (1 << 20):.1f} MiB: a submission's file may be 1 MiB at most"
        data = path.read_bytes()
    except OSError as e:
        return f"{path.name} cannot be read: {e.strerror or e}"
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
