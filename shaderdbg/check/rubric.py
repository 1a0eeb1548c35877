"""A grading rubric (``grade --rubric rubric.toml``): the papers a submission is checked against, which of its
files each applies to, and the points of each step; ``--against NAME`` is the rubric of one part, a point a step.

A rubric file::

    time_limit = 30              # seconds one submission may take, all its parts together (optional)
    total = 10                   # the score scaled to this (optional; default: the points' sum)

    [[part]]
    against = "diffuse"          # the bundled shader whose paper applies
    file = "diffuse.frag"        # the submission's file: a name or a glob, in the student's folder
    vert = "diffuse.vert"        # optional: its vertex stage (a pair's paper)
    map = { u_light_direction = "lightDir" }   # optional: names the correspondence is told
    steps = { n_dot_l = 2, diffuse = 2, frag_color = 1 }   # points; a step not listed is worth 0

A part without ``steps`` gives every step of its paper one point.
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass
from pathlib import Path

from ..errors import UsageError
from .correspond import interface
from .steps import named_steps
from .targets import bundled_scene_file, bundled_stages, paper_name

_TOP = ("part", "time_limit", "total")
_PART = ("against", "file", "map", "name", "steps", "vert")


@dataclass(frozen=True)
class Part:
    """One paper of a rubric.

    Attributes:
        name: the part's label in reports (default: its paper's name).
        against: the bundled shader whose paper applies.
        file: the fragment shader in a student's folder: a name or a glob.
        vert: the vertex stage in a student's folder (a name or a glob), or None: the paper's own.
        map: (paper, student) names given to the correspondence.
        points: (step, points) for every step of the paper, in its order (0 where the rubric lists it not).
        vert_optional: a folder without a file matching `vert` is checked with the paper's own vertex stage
            (``--against`` of a pair); else such a part fails as not submitted.
    """

    name: str
    against: str
    file: str = "*.frag"
    vert: str | None = None
    map: tuple = ()
    points: tuple = ()
    vert_optional: bool = False

    @property
    def max_points(self) -> float:
        return sum(p for _, p in self.points)


@dataclass(frozen=True)
class Rubric:
    """The parts, the time limit of one submission (None: the command's --timeout), the total scaled to (None)."""

    parts: tuple[Part, ...]
    time_limit: float | None = None
    total: float | None = None

    @property
    def max_points(self) -> float:
        return sum(p.max_points for p in self.parts)

    @property
    def max_score(self) -> float:
        """What a submission that passes every step scores."""
        return self.max_points if self.total is None else self.total

    def score(self, points: float) -> float:
        """Points earned, as a score out of ``max_score`` (rounded to 2 decimals when scaled)."""
        if self.total is None:
            return points
        return round(points * self.total / self.max_points, 2) if self.max_points else 0.0


def against(name: str, maps: tuple = ()) -> Rubric:
    """``grade --against NAME``: one part, each of NAME's steps worth a point, a .frag its file (and a .vert
    in a student's folder its vertex stage, where NAME is a pair).

    Raises:
        UsageError: a name without a paper, or a --map naming something the paper does not have.
    """
    paper_name(name, None)
    names = [*_inputs(name), *_steps(name)]
    for paper_side, _ in maps:
        if paper_side not in names:
            raise UsageError(f"--map {paper_side}=…: {name}'s paper has no input or step '{paper_side}' (its inputs "
                             f"and steps: {', '.join(names)}).")
    pair = bundled_scene_file(name).vert is not None
    return Rubric((Part(name, name, "*.frag", "*.vert" if pair else None, tuple(maps),
                        tuple((s, 1) for s in _steps(name)), vert_optional=pair),))


def load_rubric(path: str, maps: tuple = ()) -> Rubric:
    """Read and check a rubric file; `maps` (``--map``) are given to each part whose paper has the name, over
    its own ``map``.

    Raises:
        UsageError: unreadable, not TOML, an unknown key, a paper or step that does not exist, points below 0,
            a time limit or total that is not a positive number, a map naming what no paper has — in one line
            naming the key.
    """
    where = Path(path).name
    try:
        data = tomllib.loads(Path(path).read_text(encoding="utf-8"))
    except OSError as e:
        raise UsageError(f"--rubric {path}: {e.strerror or e}.") from None
    except UnicodeDecodeError:
        raise UsageError(f"--rubric {path}: not UTF-8 text.") from None
    except tomllib.TOMLDecodeError as e:
        raise UsageError(f"{where} is not valid TOML: {e}.") from None
    _known(data, _TOP, where)
    parts = data.get("part")
    if not isinstance(parts, list) or not parts or not all(isinstance(p, dict) for p in parts):
        raise UsageError(f"{where}: give at least one [[part]] table (with against = \"NAME\" and file = \"…\").")
    out = [_part(p, f"{where}: [[part]] {i + 1}", dict(maps)) for i, p in enumerate(parts)]
    for paper_side, _ in maps:
        if not any(paper_side in dict(p.map) for p in out):
            raise UsageError(f"--map {paper_side}=…: no part's paper ({', '.join(p.against for p in out)}) has an "
                             f"input or step '{paper_side}'.")
    names = [p.name for p in out]
    for n in names:
        if names.count(n) > 1:
            raise UsageError(f"{where}: two parts are named '{n}': give each a distinct name = \"…\".")
    return Rubric(tuple(out), _positive(data, "time_limit", where), _positive(data, "total", where))


def _part(table: dict, where: str, maps: dict) -> Part:
    _known(table, _PART, where)
    paper = table.get("against")
    if not isinstance(paper, str):
        raise UsageError(f"{where}: against = \"NAME\" (a bundled shader) is required.")
    try:
        paper_name(paper, None)
    except UsageError as e:
        raise UsageError(f"{where}: against = \"{paper}\": {e.message}") from None
    where = f"{where} ({paper})"
    texts = {k: table[k] for k in ("file", "vert", "name") if k in table}
    for key, value in texts.items():
        if not isinstance(value, str) or not value.strip():
            raise UsageError(f"{where}: {key} must be a non-empty string.")
    given = table.get("map", {})
    if not isinstance(given, dict) or not all(isinstance(v, str) for v in given.values()):
        raise UsageError(f"{where}: map must be a table of PAPER = \"STUDENT\" names.")
    steps = _steps(paper)
    names = [*_inputs(paper), *steps]
    for name in given:
        if name not in names:
            raise UsageError(f"{where}: map.{name}: {paper}'s paper has no input or step '{name}' (its inputs "
                             f"and steps: {', '.join(names)}).")
    maps = {k: v for k, v in maps.items() if k in names}      # --map: given to the parts whose paper has the name
    listed = table.get("steps")
    if listed is None:
        points = tuple((s, 1) for s in steps)
    else:
        if not isinstance(listed, dict):
            raise UsageError(f"{where}: steps must be a table of STEP = POINTS.")
        for step, value in listed.items():
            if step not in steps:
                raise UsageError(f"{where}: steps.{step}: {paper}'s paper has no step '{step}' "
                                 f"(its steps: {', '.join(steps)}).")
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) or value < 0:
                raise UsageError(f"{where}: steps.{step} = {value!r}: points must be a number, 0 or more.")
        points = tuple((s, listed.get(s, 0)) for s in steps)
    return Part(texts.get("name", paper), paper, texts.get("file", "*.frag"), texts.get("vert"),
                tuple({**given, **maps}.items()), points)


def _steps(paper: str) -> list[str]:
    return [s.variable for s in named_steps(paper)]


def _inputs(paper: str) -> list[str]:
    """The paper's inputs a map may name: its shader's inputs and uniforms (both stages of a pair)."""
    own = bundled_stages(paper)
    return list(dict.fromkeys(n for sh in (own.vertex, own.fragment) if sh is not None for n in interface(sh)))


def _known(table: dict, keys: tuple[str, ...], where: str) -> None:
    for key in table:
        if key not in keys:
            raise UsageError(f"{where}: unknown key '{key}' (known: {', '.join(keys)}).")


def _positive(data: dict, key: str, where: str) -> float | None:
    value = data.get(key)
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) or value <= 0:
        raise UsageError(f"{where}: {key} = {value!r}: give a number above 0.")
    return value
