"""The least scene that drives a fragment shader: held and swept inputs, uniforms, textures, frame size."""

from __future__ import annotations

import numbers
import re
from dataclasses import dataclass, field

import numpy as np

from ..errors import BadValue, NotCapturable, UnknownVariable
from ..instrument.plan import leaf_paths, path_type
from ..syntax.model import ShaderInfo, Variable
from ..types import KIND_DTYPES, GlslType
from .image import load_image

DEFAULT_SIZE = (64, 64)
MAX_SIZE = 4096
#: what an unbound sampler reads: opaque white, neutral under multiplication
DEFAULT_TEXEL = (255, 255, 255, 255)

_PATH_RE = re.compile(r"^([A-Za-z_]\w*)((?:\.[A-Za-z_]\w*|\[\d+\])*)$")


@dataclass
class SceneSpec:
    """What the person asked for, as given (strings or numbers), before it meets the shader.

    Attributes:
        set: name -> value ("0,0,1", 0.5, [0, 0, 1], True).
        vary: name -> (A, B), swept across x at pixel centres.
        vary_y: name -> (A, B), swept across y.
        textures: sampler name -> image file.
        size: (width, height).
    """

    set: dict = field(default_factory=dict)
    vary: dict = field(default_factory=dict)
    vary_y: dict = field(default_factory=dict)
    textures: dict = field(default_factory=dict)
    size: tuple[int, int] = DEFAULT_SIZE

    def merged_over(self, base: "SceneSpec") -> "SceneSpec":
        """This spec on top of `base` (a bundled shader's default scene): given names win."""
        names = set(self.set) | set(self.vary) | set(self.vary_y)

        def keep(d):
            return {k: v for k, v in d.items() if k not in names}
        return SceneSpec({**keep(base.set), **self.set}, {**keep(base.vary), **self.vary},
                         {**keep(base.vary_y), **self.vary_y}, {**base.textures, **self.textures},
                         self.size)


@dataclass
class Binding:
    """One input or uniform path and the value it is given.

    Attributes:
        path: as written in GLSL (``u_lights[1].color``).
        variable: its declaration.
        gtype: its type.
        value: (C,) for a held value, (H, W, C) for a swept one, None when left to the shader.
        how: "held", "vary-x", "vary-y", "default" (0), "shader" (the uniform's initializer),
            "composed" (an input vector put together from its components' bindings).
        part_of: for a component (``v_uv.x``) of an input: the vector it was composed into.
        ends: (A, B) for a sweep.
    """

    path: str
    variable: Variable
    gtype: GlslType
    value: np.ndarray | None
    how: str
    ends: tuple[np.ndarray, np.ndarray] | None = None
    part_of: str | None = None

    @property
    def swept(self) -> bool:
        """Whether the value differs per pixel (it then reaches the shader through a texture)."""
        return self.how.startswith("vary") or self.how == "composed"


@dataclass
class Scene:
    """A spec resolved against one shader: every input and uniform path with its value."""

    size: tuple[int, int]
    bindings: dict[str, Binding]
    textures: dict[str, tuple[str, np.ndarray]]     # sampler -> (description, RGBA8 pixels, row 0 at bottom)
    samplers: dict[str, str] = field(default_factory=dict)   # other sampler kinds -> type (default textures)

    @property
    def swept_paths(self) -> list[str]:
        return [p for p, b in self.bindings.items() if b.swept and b.part_of is None]

    def per_pixel(self, path: str) -> np.ndarray:
        """The value of `path` at every pixel, (H, W, C): the array a paper reference receives."""
        return _per_pixel(self.bindings[path], self.size)


def parse_size(text: str) -> tuple[int, int]:
    """'64x32' -> (64, 32).

    Raises:
        BadValue: not WxH with 1 ≤ W, H ≤ 4096.
    """
    m = re.fullmatch(r"\s*(\d+)\s*[xX×]\s*(\d+)\s*", str(text))
    if not m:
        raise BadValue(f"bad size '{text}': expected WxH, e.g. 64x64.")
    w, h = int(m.group(1)), int(m.group(2))
    if not (1 <= w <= MAX_SIZE and 1 <= h <= MAX_SIZE):
        raise BadValue(f"bad size '{text}': width and height must be 1 to {MAX_SIZE}.")
    return w, h


def parse_assignment(text: str, option: str = "--set") -> tuple[str, str]:
    """'NAME=VALUE' -> (NAME, VALUE).

    Raises:
        BadValue: no '=' or an empty side.
    """
    name, sep, value = str(text).partition("=")
    if not sep or not name.strip() or not value.strip():
        raise BadValue(f"malformed {option} '{text}': expected NAME=VALUE, e.g. {option} u_shininess=32.")
    return name.strip(), value.strip()


def _sweep_components_hint(var: Variable | None, path: str, options: set[str]) -> str:
    """For a vector swept across both axes: sweep one component each way."""
    m = re.fullmatch(r"[biu]?vec([234])", var.type) if var is not None and not var.array else None
    if options != {"--vary", "--vary-y"} or m is None:
        return ""
    rest = f" (--set {path}.z=… holds the rest)" if int(m.group(1)) > 2 else ""
    return f" To sweep its components one along each axis: --vary {path}.x=A:B --vary-y {path}.y=A:B{rest}."


def parse_sweep(name: str, text) -> tuple[str, str]:
    """'A:B' (components comma-separated) -> (A, B) as strings; a pair passes through."""
    if isinstance(text, (tuple, list)) and len(text) == 2:
        return text[0], text[1]
    a, sep, b = str(text).partition(":")
    if not sep or not a.strip() or not b.strip():
        raise BadValue(f"malformed sweep for '{name}': '{text}'; expected A:B, e.g. --vary {name}=0:1 "
                       f"or --vary n=0,0,1:1,0,0.")
    return a.strip(), b.strip()


def parse_point(text: str) -> tuple[int, int]:
    """'X,Y' -> (X, Y)."""
    m = re.fullmatch(r"\s*(\d+)\s*,\s*(\d+)\s*", str(text))
    if not m:
        raise BadValue(f"bad pixel '{text}': expected X,Y (GL window coordinates, origin bottom-left).")
    return int(m.group(1)), int(m.group(2))


def parse_points(at) -> list[tuple[int, int]] | None:
    """The pixels an `at=` names, as people write them: one point or several.

    Args:
        at: None; one point, ``(x, y)`` or ``"x,y"``; or a list of such points.

    Returns:
        [(x, y)], or None for None.

    Raises:
        BadValue: something that is not a point.
    """
    if at is None:
        return None
    if isinstance(at, str) or (len(at) == 2 and all(isinstance(c, numbers.Integral) for c in at)):
        at = [at]
    out = []
    for p in at:
        if isinstance(p, str):
            out.append(parse_point(p))
            continue
        try:
            x, y = p
        except (TypeError, ValueError):
            raise BadValue(f"bad pixel {p!r}: expected (x, y) (GL window coordinates, origin bottom-left).") from None
        if not all(isinstance(c, numbers.Integral) for c in (x, y)):
            raise BadValue(f"bad pixel {p!r}: x and y must be whole numbers.")
        out.append((int(x), int(y)))
    return out


def value_of(text, gtype: GlslType, name: str) -> np.ndarray:
    """A --set value as a (C,) array of the type's kind.

    One number fills every component of a vector, or the diagonal of a matrix
    (as GLSL's constructors do); otherwise give every component (matrices column-major).

    Raises:
        BadValue: wrong count, not a number, a fraction for an integer type.
    """
    items = _items(text)
    n = gtype.components
    try:
        numbers = [_number(item, gtype.kind) for item in items]
    except ValueError as e:
        raise BadValue(f"bad value for '{name}' ({gtype.name}): {e}.") from None
    if len(numbers) == 1 and n > 1:
        if gtype.is_matrix:
            numbers = [numbers[0] if c == r else 0 for c in range(gtype.columns) for r in range(gtype.rows)]
        else:
            numbers = numbers * n
    if len(numbers) != n:
        layout = " (column-major)" if gtype.is_matrix else ""
        raise BadValue(f"bad value for '{name}': {gtype.name} takes {n} components{layout}, "
                       f"got {len(numbers)} ('{_show(text)}').")
    return np.array(numbers, dtype=KIND_DTYPES[gtype.kind])


def _items(text) -> list:
    if isinstance(text, np.ndarray):
        return text.ravel().tolist()
    if isinstance(text, (list, tuple)):
        return [x for item in text for x in (_items(item) if isinstance(item, (list, tuple, np.ndarray)) else [item])]
    if isinstance(text, (bool, int, float, np.number, np.bool_)):
        return [text]
    s = str(text).strip()
    s = re.sub(r"^\w*\((.*)\)$", r"\1", s)   # accept vec3(0, 0, 1) as well as 0,0,1
    return [p.strip() for p in s.split(",")] if s else []


#: the values an integer kind holds
INT_RANGES = {"int": (-2 ** 31, 2 ** 31 - 1), "uint": (0, 2 ** 32 - 1)}
_INT_RE = re.compile(r"^[+-]?(0x[0-9a-f]+|\d+)u?$")


def _number(item, kind: str):
    if isinstance(item, (bool, np.bool_)):
        return bool(item) if kind == "bool" else int(item)
    s = str(item).strip().lower()
    if kind == "bool":
        if s in ("true", "1", "1.0"):
            return True
        if s in ("false", "0", "0.0"):
            return False
        raise ValueError(f"'{item}' is not true or false")
    if kind != "float" and isinstance(item, (str, int, np.integer)) and _INT_RE.match(s.replace("_", "")):
        digits = s.replace("_", "").rstrip("u")      # exact: an integer literal never goes through a float
        x = int(digits, 16 if "0x" in digits else 10)
    else:
        try:
            x = float(s.rstrip("u")) if isinstance(item, str) else float(item)
        except (ValueError, OverflowError):
            raise ValueError(f"'{item}' is not a number") from None
        if kind == "float":
            if np.isfinite(x) and abs(x) > float(np.finfo(np.float32).max):
                raise ValueError(f"'{item}' is beyond float32's range (±{float(np.finfo(np.float32).max):.7g})")
            return x
        if not np.isfinite(x) or x != int(x):
            raise ValueError(f"'{item}' is not an integer")
        x = int(x)
    if kind == "uint" and x < 0:
        raise ValueError(f"'{item}' is negative")
    lo, hi = INT_RANGES[kind]
    if not lo <= x <= hi:
        raise ValueError(f"'{item}' is out of {kind}'s range ({lo} to {hi})")
    return x


def _show(text) -> str:
    return text if isinstance(text, str) else ",".join(map(str, _items(text)))


def resolve(info: ShaderInfo, spec: SceneSpec) -> Scene:
    """Give every input and uniform path of the shader its value for this scene.

    Args:
        info: the parsed shader.
        spec: what the person asked for.

    Returns:
        The Scene. Inputs not given are held at 0; uniforms not given keep the
        shader's own initializer (0 without one); samplers not given read white.

    Raises:
        UnknownVariable: a name that is no input or uniform (close matches offered).
        BadValue: a malformed value, or a name given twice.
        NotCapturable: a struct or array named where a field or element is needed.
    """
    w, h = spec.size
    holdable = {v.name: v for v in info.globals if v.storage in ("in", "uniform", "buffer")}
    bindings: dict[str, Binding] = {}
    seen: dict[str, str] = {}       # as given -> option
    elements: dict[str, str] = {}   # as expanded -> what gave it
    for option, table in (("--set", spec.set), ("--vary", spec.vary), ("--vary-y", spec.vary_y)):
        for path, raw in table.items():
            path = path.replace(" ", "")
            if path in seen:
                raise BadValue(f"'{path}' is given by both {seen[path]} and {option}; give it once."
                               + _sweep_components_hint(holdable.get(path), path, {seen[path], option}))
            seen[path] = option
            for elem_path, var, gtype, elem_raw in _expand(info, holdable, path, raw, option):
                if elem_path in bindings:
                    raise BadValue(f"'{elem_path}' is given by both {elements[elem_path]} and {option}; "
                                   f"give it once.")
                elements[elem_path] = f"{option} {path}" if elem_path != path else option
                if gtype.kind == "bool" and option != "--set":
                    raise BadValue(f"cannot sweep bool '{elem_path}'; hold it with --set.")
                if option == "--set":
                    bindings[elem_path] = Binding(elem_path, var, gtype, value_of(elem_raw, gtype, elem_path), "held")
                    continue
                a_raw, b_raw = parse_sweep(elem_path, elem_raw)
                a, b = value_of(a_raw, gtype, elem_path), value_of(b_raw, gtype, elem_path)
                if not (np.isfinite(a.astype(np.float64)).all() and np.isfinite(b.astype(np.float64)).all()):
                    raise BadValue(f"cannot sweep '{elem_path}' from {_show(a_raw)} to {_show(b_raw)}: "
                                   f"a sweep's ends must be finite (hold Inf or NaN with --set).")
                along_x = option == "--vary"
                bindings[elem_path] = Binding(elem_path, var, gtype, sweep(a, b, (w, h), along_x),
                                              "vary-x" if along_x else "vary-y", (a, b))
    for var in holdable.values():
        if "sampler" in var.type:
            continue
        for path, gtype in leaf_paths(info, var):
            if path in bindings:
                continue
            if var.storage in ("in", "buffer"):     # a storage block, held: zero unless given
                zero = np.zeros(gtype.components, KIND_DTYPES[gtype.kind])
                bindings[path] = Binding(path, var, gtype, zero, "default")
            else:
                bindings[path] = Binding(path, var, gtype, None, "shader")
    _compose_components(bindings, (w, h))
    return Scene((w, h), bindings, _textures(info, spec), default_samplers(info))


_SWIZZLE = {c: i for letters in ("xyzw", "rgba", "stpq") for i, c in enumerate(letters)}


def _compose_components(bindings: dict[str, Binding], size: tuple[int, int]) -> None:
    """Fold component bindings of an input (``v_uv.x`` swept across x, ``v_uv.y`` across y)
    into one per-pixel value of the vector, which is what reaches the shader."""
    w, h = size
    for path, part in list(bindings.items()):
        root, dot, swizzle = path.rpartition(".")
        whole = bindings.get(root) if dot else None
        if whole is None or whole.variable.storage != "in" or whole.gtype.rows < 2 or part.part_of:
            continue
        if any(c not in _SWIZZLE or _SWIZZLE[c] >= whole.gtype.rows for c in swizzle):
            continue
        base = bindings[root]
        if base.how != "composed":
            base = Binding(root, base.variable, base.gtype, _per_pixel(base, size).copy(), "composed")
            bindings[root] = base
        values = _per_pixel(part, size)
        for k, c in enumerate(swizzle):
            base.value[..., _SWIZZLE[c]] = values[..., k]
        part.part_of = root


def _per_pixel(b: Binding, size: tuple[int, int]) -> np.ndarray:
    w, h = size
    if b.value is None:
        return np.zeros((h, w, b.gtype.components), KIND_DTYPES[b.gtype.kind])
    return b.value if b.value.ndim == 3 else np.broadcast_to(b.value, (h, w, b.value.shape[0]))


def _expand(info, holdable, path, raw, option):
    """Yield (path, variable, type, value) for one given name; a whole array expands to its elements."""
    m = _PATH_RE.match(path.replace(" ", ""))
    if m is None or m.group(1) not in holdable:
        known = [n for n in holdable] + [f"{v.name}.{f[0]}" for v in holdable.values() for f in info.structs.get(v.type, [])]
        raise UnknownVariable(path, known, what=f"input or uniform for {option}")
    var = holdable[m.group(1)]
    path = m.group(1) + m.group(2)
    if "sampler" in var.type:
        raise BadValue(f"'{path}' is a {var.type}; give it an image with --texture {path}=FILE.png.")
    try:
        gtype = path_type(info, var, m.group(1), m.group(2))
    except NotCapturable:
        elements = _array_elements(info, var, m.group(2))
        if elements is None or option != "--set":
            raise
        items = _items(raw)
        each = len(items) // len(elements) if elements else 0
        if not elements or each * len(elements) != len(items) or each == 0:
            raise BadValue(f"bad value for '{path}': expected {len(elements)} elements, got {len(items)} numbers.")
        for i, elem_type in enumerate(elements):
            yield f"{path}[{i}]", var, elem_type, items[i * each:(i + 1) * each]
        return
    if gtype is None:
        raise BadValue(f"cannot tell the type of '{path}' from the shader's declarations.")
    yield path, var, gtype, raw


def _array_elements(info, var, rest) -> list[GlslType] | None:
    """The element types of an array of scalars/vectors named by `rest`, or None."""
    if rest or len(var.array) != 1 or not var.array[0].isdigit():
        return None
    try:
        t = path_type(info, var, var.name, "[0]")
    except NotCapturable:
        return None
    return [t] * int(var.array[0]) if t is not None else None


def sweep(a: np.ndarray, b: np.ndarray, size: tuple[int, int], along_x: bool) -> np.ndarray:
    """value = A + (B − A)·(i + 0.5)/N at pixel centres, in float64, then rounded to the type.

    Returns:
        (H, W, C) array; integers round to nearest.
    """
    w, h = size
    n = w if along_x else h
    t = (np.arange(n, dtype=np.float64) + 0.5) / n
    a64, b64 = a.astype(np.float64), b.astype(np.float64)
    line = a64[None, :] + (b64 - a64)[None, :] * t[:, None]            # (n, C)
    if a.dtype.kind in "iu":
        line = np.rint(line)
    line = line.astype(a.dtype)
    if along_x:
        return np.ascontiguousarray(np.broadcast_to(line[None, :, :], (h, w, a.shape[0])))
    return np.ascontiguousarray(np.broadcast_to(line[:, None, :], (h, w, a.shape[0])))


def _textures(info: ShaderInfo, spec: SceneSpec) -> dict[str, tuple[str, np.ndarray]]:
    samplers = {v.name: v for v in info.globals if v.storage == "uniform" and "sampler" in v.type}
    out = {}
    for name, file in spec.textures.items():
        if name not in samplers:
            raise UnknownVariable(name, list(samplers), what="sampler for --texture")
        if samplers[name].type != "sampler2D":
            raise BadValue(f"--texture '{name}': only sampler2D takes an image (it is {samplers[name].type}).")
        out[name] = (str(file), load_image(file))
    for name, var in samplers.items():
        if name not in out and var.type == "sampler2D":
            out[name] = ("1x1 white (default)", np.array(DEFAULT_TEXEL, np.uint8).reshape(1, 1, 4))
    return out


def default_samplers(info: ShaderInfo) -> dict[str, str]:
    """Samplers of other kinds than sampler2D (3D, cube, shadow, array, integer), by name -> type:
    each gets a 1x1 default texture of its kind, so no sampler reads what an earlier draw left."""
    return {v.name: v.type for v in info.globals
            if v.storage == "uniform" and "sampler" in v.type and v.type != "sampler2D" and not v.array}
