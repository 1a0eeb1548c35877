"""Names as students write them: `u_light_position` ~ `lightPos` ~ `uLightPosition`, the --map overrides, and
a scene moved from the paper's names to the copy's.

A name is split into lower-case words (underscores and camelCase), a storage prefix (`u`,
`v`, `a`, `in`, `out`…) dropped; two names are alike when their words are, a word standing
for another that it abbreviates (`pos` for `position`, `dir` for `direction`).
"""

from __future__ import annotations

import difflib
import re
from pathlib import Path

from ..errors import BadValue, UsageError
from ..scene.spec import SceneSpec

try:
    import tomllib
except ModuleNotFoundError:  # Python 3.10
    import tomli as tomllib

#: the words a name may start with to say where it is stored, not what it is
_PREFIXES = {"u", "v", "a", "i", "o", "f", "in", "out", "frag", "vs", "fs", "uni", "var"}
#: abbreviations that are not a prefix of their word
_SYNONYMS = {"colour": "color", "col": "color", "clr": "color", "norm": "normal", "nrm": "normal",
             "lgt": "light", "pt": "point", "eye": "view", "camera": "view", "cam": "view",
             "shine": "shininess", "shiny": "shininess", "exp": "shininess", "tex": "texture"}
#: how alike two names must be for an input to be matched by name
NAME_MATCH = 0.75


def words(name: str, synonyms: bool = True) -> list[str]:
    """The words of a name, lower case, its storage prefix dropped: ``uLightPos`` -> [light, pos]; a word that
    stands for another replaced by it (``eye`` -> ``view``), unless `synonyms` is False."""
    parts = [p.lower() for chunk in re.split(r"[_\W]+", name) if chunk
             for p in re.findall(r"[A-Z]+(?![a-z])|[A-Z]?[a-z]+|\d+", chunk)]
    while len(parts) > 1 and parts[0] in _PREFIXES:
        parts = parts[1:]
    return [_SYNONYMS.get(p, p) for p in parts] if synonyms else parts


def names_say(chosen: dict, paper: dict[str, str], types: dict[str, str] | None = None) -> dict | None:
    """The assignment of inputs the names settle where behaviour chose a swap: a student's input mapped to one
    paper input whose words hold a word only another paper input has (``eyePositionUniform`` for
    `u_light_position`, `eye` being `u_eye_position`'s alone), and none of its own, is given that one, and the
    other's input takes its place. Phong's R·V and Blinn-Phong's H are the same with the light and the eye
    swapped: a diffuse term written with N·V reproduces the paper under the swap, and only the names tell the
    mistake. A one-letter name spells the words it starts (``uniform vec3 l, e;``: `e` is the eye's). None where
    the names say nothing against the choice.

    Args:
        chosen: paper input -> the student's input name (a GLSL 1.x route is left as it is).
        paper: the paper's inputs -> their types (only inputs of one type swap).
        types: a student's struct member -> its struct's type, whose words count too (``cu.position`` of a
            ``Camera``).
    """
    count: dict[str, int] = {}
    every = {p: set(words(p)) | set(words(p, synonyms=False)) for p in paper}
    for p in paper:
        for w in every[p]:
            count[w] = count.get(w, 0) + 1
    own = {p: {w for w in every[p] if count[w] == 1} for p in paper}
    of = {s: p for p, s in chosen.items() if isinstance(s, str)}
    out = dict(chosen)

    def spelled(s: str) -> set[str]:
        if len(s) == 1:     # a letter stands for every word it starts (`e`: eye; `d`: diffuse or direction)
            return {w for q in paper for w in every[q] if w[0] == s.lower()}
        return set(words(s)) | set(words((types or {}).get(s, "")))

    def may_be(s: str, p: str) -> bool:
        """Whether the name may say `p`: a word only `p` has, or any of its words for a letter."""
        return bool((every[p] if len(s) == 1 else own[p]) & spelled(s))

    for s, p in of.items():
        said = [q for q in paper if q != p and paper[q] == paper[p] and own[q] & spelled(s)]
        if len(said) != 1 or may_be(s, p) or not isinstance(out.get(said[0]), str):
            continue
        q = said[0]
        other = out[q]
        if may_be(other, q):
            continue
        out[p], out[q] = other, s
    return out if out != chosen else None


def swap_text(chosen: dict, named: dict) -> str:
    """The sentence on a swap the names settled (``names_say``), with the --map that undoes it."""
    changed = [p for p in named if named[p] != chosen.get(p)]
    return ("the names settle " + ", ".join(f"{p} → {named[p]}" for p in changed) + ", though "
            + ", ".join(f"{p} → {chosen[p]}" for p in changed) + " reproduces the paper better: settle it with "
            + " ".join(f"--map {p}={chosen[p]}" for p in changed) + " if the values are right.")


def _same_word(a: str, b: str) -> bool:
    short, long_ = sorted((a, b), key=len)
    return short == long_ or (len(short) >= 3 and long_.startswith(short))


def similarity(a: str, b: str) -> float:
    """How alike two names are, 0 … 1: 1 the same words, 0.9 one abbreviates the other word by word, or
    the same letters split into words otherwise (``NdotL``: camelCase reads `Ndot`, `L`; ``n_dot_l``),
    0.85 one is the other's initials (``Ld``, ``light_diffuse``), else their letters' likeness
    (difflib), scaled below 0.8."""
    wa, wb = words(a), words(b)
    if wa == wb:
        return 1.0
    if len(wa) == len(wb) and all(_same_word(x, y) for x, y in zip(wa, wb)):
        return 0.9
    if len(wa) + len(wb) > 2 and "".join(wa) == "".join(wb):
        return 0.9
    for one, many in ((wa, wb), (wb, wa)):      # initials: Ld for light_diffuse
        if len(one) == 1 and len(many) > 1 and one[0] == "".join(w[0] for w in many):
            return 0.85
    return 0.8 * difflib.SequenceMatcher(None, "".join(wa), "".join(wb)).ratio()


def parse_maps(items: tuple[str, ...] | list[str], map_file: str | None = None) -> tuple[tuple[str, str], ...]:
    """``--map PAPER=STUDENT`` (repeatable) over a ``--map-file`` (a TOML table ``paper = "student"``, at
    the top or under ``[map]``); a --map wins over the file.

    Raises:
        BadValue: a --map without '=', an unreadable or malformed file, a name given twice.
    """
    out: dict[str, str] = {}
    if map_file is not None:
        try:
            data = tomllib.loads(Path(map_file).read_text())
        except OSError as e:
            raise BadValue(f"--map-file {map_file}: {e.strerror or e}.") from None
        except tomllib.TOMLDecodeError as e:
            raise BadValue(f"--map-file {map_file}: not valid TOML: {e}") from None
        table = data.get("map", data)
        for paper, student in table.items():
            if not isinstance(student, str):
                raise BadValue(f"--map-file {map_file}: '{paper}' must name a variable as a string.")
            out[paper] = student
    given: set[str] = set()
    for item in items:
        paper, eq, student = (part.strip() for part in item.partition("="))
        if not eq or not paper or not student:
            raise BadValue(f"--map '{item}': give PAPER=STUDENT, e.g. --map u_light_direction=lightDir.")
        if paper in given:
            raise UsageError(f"--map {paper} is given twice.")
        given.add(paper)
        out[paper] = student
    return tuple(out.items())


def translate(spec: SceneSpec, names: dict[str, str]) -> SceneSpec:
    """`spec` with each path renamed by the longest of `names` it starts with (a root, ``u_lights`` of
    ``u_lights[1].color``, or a struct member, ``light.position``); others left out."""
    def moved(table: dict) -> dict:
        out = {}
        for key, value in table.items():
            renamed = rename(key, names)
            if renamed is not None:
                out[renamed] = value
        return out
    return SceneSpec(moved(spec.set), moved(spec.vary), moved(spec.vary_y), moved(spec.textures), spec.size)


def rename(path: str, names: dict[str, str]) -> str | None:
    """`path` under `names` (old -> new, each a root or a member path): the longest old name that is
    `path` or a part of it (followed by ``.`` or ``[``) replaced; None where none is."""
    for end in sorted({len(path)} | {i for i, ch in enumerate(path) if ch in ".["}, reverse=True):
        if path[:end] in names:
            return names[path[:end]] + path[end:]
    return None
