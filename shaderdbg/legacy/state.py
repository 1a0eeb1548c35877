"""OpenGL 2.1's fixed-function state: its initial values and derivations in numpy, and what one inspection was given."""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from ..errors import BadValue
from .builtins import PATH_RE, UNIFORMS, leaf_type

if TYPE_CHECKING:      # a type only: translate builds on this module
    from .translate import Translation


# A value is named by its legacy leaf path (gl_LightSource[0].diffuse, gl_ModelViewMatrix),
# flat float64, matrices column-major. Both shader stages read one state: `fixed_function_state`
# holds each value at the value given, else derives it from its sources as fixed-function GL
# does, else gives it OpenGL 2.1's initial value. legacy.py decides which paths a shader reads.


#: OpenGL 2.1's initial state (glspec21, tables 6.x); light 0 differs, see `default`
_DEFAULTS = {
    "gl_LightSource.ambient": (0, 0, 0, 1), "gl_LightSource.diffuse": (0, 0, 0, 1),
    "gl_LightSource.specular": (0, 0, 0, 1), "gl_LightSource.position": (0, 0, 1, 0),
    "gl_LightSource.spotDirection": (0, 0, -1), "gl_LightSource.spotExponent": (0,),
    "gl_LightSource.spotCutoff": (180,), "gl_LightSource.constantAttenuation": (1,),
    "gl_LightSource.linearAttenuation": (0,), "gl_LightSource.quadraticAttenuation": (0,),
    "Material.emission": (0, 0, 0, 1), "Material.ambient": (0.2, 0.2, 0.2, 1),
    "Material.diffuse": (0.8, 0.8, 0.8, 1), "Material.specular": (0, 0, 0, 1), "Material.shininess": (0,),
    "gl_LightModel.ambient": (0.2, 0.2, 0.2, 1),
    "gl_Fog.color": (0, 0, 0, 0), "gl_Fog.density": (1,), "gl_Fog.start": (0,), "gl_Fog.end": (1,),
    # GL's initial current values: what a vertex shader reads as gl_Color, gl_SecondaryColor and
    # gl_FogCoord; with no vertex stage, also the varyings that fixed-function vertex processing
    # (lighting off) passes on to the fragment stage
    "gl_Color": (1, 1, 1, 1), "gl_SecondaryColor": (0, 0, 0, 1), "gl_TexCoord": (0, 0, 0, 1),
    "gl_FogFragCoord": (0,), "gl_FogCoord": (0,),
}


@dataclass(frozen=True)
class StateValue:
    """One fixed-function value: flat float64 (matrices column-major), and where it came from.

    how: "held" (given), "default" (OpenGL 2.1's) or "derived" (from ``sources``).
    """

    value: np.ndarray
    how: str
    sources: tuple[str, ...] = ()


def default(path: str) -> np.ndarray:
    """OpenGL 2.1's initial value of a legacy leaf path (every matrix identity), flat float64.

    Raises:
        KeyError: a path with no initial value of its own (a derived one, a mesh attribute).
    """
    root, index, fname = PATH_RE.match(path).groups()
    if "Matrix" in root:
        return np.eye(3 if root == "gl_NormalMatrix" else 4).ravel()
    if root == "gl_LightSource" and index == "0" and fname in ("diffuse", "specular"):
        return np.ones(4)
    key = f"Material.{fname}" if root.endswith("Material") else f"{root}.{fname}" if fname else root
    # GL holds its state in single precision: 0.2 is float32(0.2) before anything derives from it
    return np.asarray(_DEFAULTS[key], np.float32).astype(np.float64)


def _rule(path: str):
    """(sources, function) for a derived value, or None (a value of its own)."""
    root, index, fname = PATH_RE.match(path).groups()
    light = f"gl_LightSource[{index}]"
    if root == "gl_LightSource" and fname == "halfVector":
        return (f"{light}.position",), _half_vector
    if root == "gl_LightSource" and fname == "spotCosCutoff":
        return (f"{light}.spotCutoff",), lambda c: np.array([-1.0 if c[0] == 180 else math.cos(math.radians(c[0]))])
    if root in ("gl_FrontLightProduct", "gl_BackLightProduct"):
        material = root.replace("LightProduct", "Material")
        return (f"{light}.{fname}", f"{material}.{fname}"), lambda l, m: np.append(l[:3] * m[:3], m[3])
    if root in ("gl_FrontLightModelProduct", "gl_BackLightModelProduct"):
        m = root.replace("LightModelProduct", "Material")
        return (("gl_LightModel.ambient", f"{m}.ambient", f"{m}.emission", f"{m}.diffuse"),
                lambda a, ma, e, md: np.append(a[:3] * ma[:3] + e[:3], md[3]))
    if root == "gl_Fog" and fname == "scale":
        return ("gl_Fog.start", "gl_Fog.end"), _fog_scale
    if root == "gl_ModelViewProjectionMatrix":
        return ("gl_ProjectionMatrix", "gl_ModelViewMatrix"), lambda p, mv: _flat(_mat(p) @ _mat(mv))
    if root == "gl_NormalMatrix":
        return ("gl_ModelViewMatrix",), lambda mv: _flat(_inverse(_mat(mv)[:3, :3], "the upper-left 3x3 of "
                                                                   "gl_ModelViewMatrix", path).T)
    for form in ("InverseTranspose", "Inverse", "Transpose"):
        if root.endswith("Matrix" + form):
            base = root[:-len(form)] + (f"[{index}]" if index is not None else "")
            if form == "Transpose":
                return (base,), lambda m: _flat(_mat(m).T)
            inverse = functools.partial(_inverse, what=base, path=path)
            return (base,), (lambda m: _flat(inverse(_mat(m)).T)) if form == "InverseTranspose" \
                else (lambda m: _flat(inverse(_mat(m))))
    return None


def fixed_function_state(given: dict[str, np.ndarray], paths) -> dict[str, StateValue]:
    """The fixed-function values at `paths`, following their sources as fixed-function GL does.

    A value given is used as it is (a derived one too: what derives from it then
    follows it). Otherwise: spotCosCutoff = cos(spotCutoff) (−1 for 180);
    halfVector = normalize(normalize(position.xyz) + (0, 0, 1)), w 1 (an infinite
    viewer, as GL 2.1 and Mesa compute it); light products = light × material per
    rgb, alpha the material's; sceneColor = lightModel.ambient × material.ambient +
    emission, alpha the material diffuse's; gl_ModelViewProjectionMatrix = P·MV;
    gl_NormalMatrix = transpose(inverse(mat3(MV))); Inverse/Transpose forms of
    their matrix; gl_Fog.scale = 1/(end − start). Everything else: OpenGL 2.1's default.

    Args:
        given: legacy path -> value (flat, matrices column-major).
        paths: the legacy leaf paths wanted.

    Returns:
        path -> StateValue for every path wanted and every source it was derived from.

    Raises:
        BadValue: a derived value that does not exist (a singular matrix, fog end = start).
    """
    memo: dict[str, StateValue] = {}

    def value(path: str) -> StateValue:
        if path not in memo:
            rule = None if path in given else _rule(path)
            if path in given:
                memo[path] = StateValue(np.asarray(given[path], np.float64), "held")
            elif rule is not None:
                sources, fn = rule
                memo[path] = StateValue(np.asarray(fn(*(value(s).value for s in sources)), np.float64),
                                        "derived", sources)
            else:
                memo[path] = StateValue(default(path), "default")
        return memo[path]

    for p in paths:
        value(p)
    return memo


def _normalize(v: np.ndarray) -> np.ndarray:
    n = np.linalg.norm(v)
    return v / n if n > 0 else v      # as Mesa's NORMALIZE_3FV: a zero vector stays zero


def _half_vector(position: np.ndarray) -> np.ndarray:
    return np.append(_normalize(_normalize(position[:3]) + np.array([0.0, 0.0, 1.0])), 1.0)


def _fog_scale(start: np.ndarray, end: np.ndarray) -> np.ndarray:
    if end[0] == start[0]:
        raise BadValue("gl_Fog.end equals gl_Fog.start: gl_Fog.scale = 1/(end − start) does not exist; "
                       "set gl_Fog.scale yourself.")
    return 1.0 / (end - start)


def _mat(flat: np.ndarray) -> np.ndarray:
    n = math.isqrt(len(flat))
    return np.asarray(flat, np.float64).reshape(n, n).T     # column-major flat -> m[row, column]


def _flat(m: np.ndarray) -> np.ndarray:
    return np.asarray(m).T.ravel()


def _inverse(m: np.ndarray, what: str, path: str) -> np.ndarray:
    if abs(np.linalg.det(m)) < 1e-30:
        raise BadValue(f"{what} is singular, so {path} does not exist; set {path} yourself.")
    return np.linalg.inv(m)


@dataclass
class LegacyState:
    """What one inspection of a legacy shader translated, and the fixed-function state it was given.

    Attributes:
        translation: the shader's translation.
        probe: the probe as the user wrote it.
        values: legacy path -> state value, for every legacy uniform the shader declares.
        defaulted: built-in inputs held at GL's initial value (not given).
        extra: values given or used as sources that the shader does not read itself.
        reads: the legacy paths the shader reads.
    """

    translation: Translation
    probe: str
    values: dict[str, StateValue]
    defaulted: set[str]
    extra: dict[str, StateValue]
    reads: set[str]

    def entries(self, entries: dict[str, dict]) -> dict[str, dict]:
        """Report entries (``report.inputs``) under their legacy names, with the state's origins.

        Unread fixed-function values at their defaults are left out; the state the
        shader does not read itself but that was given, or that a derived value
        came from, is added.

        Args:
            entries: translated path -> entry, as the report made them.

        Returns:
            name -> entry, legacy built-ins by their legacy paths.
        """
        out = {}
        for path, entry in entries.items():
            kept = self._entry(path, dict(entry))
            if kept is not None:
                out[kept[0]] = kept[1]
        return out | self.unbound()

    def _entry(self, path: str, entry: dict) -> tuple[str, dict] | None:
        legacy = self.translation.legacy_path(path)
        if legacy == path:
            return path, entry
        v = self.values.get(legacy)
        if v is not None and not entry["how"].startswith("vary"):
            entry["how"] = v.how
            if v.sources:
                entry["from"] = list(v.sources)
        elif legacy in self.defaulted:
            entry["how"] = "default"
        if legacy not in self.reads and entry["how"] in ("default", "derived"):
            return None
        return legacy, entry

    def unbound(self) -> dict[str, dict]:
        """Report entries for state the shader does not read itself: given, or a source of a derived value."""
        out = {}
        for path, v in sorted(self.extra.items()):
            feeds = sorted(p for p, w in self.values.items() if path in w.sources)
            out[path] = {"type": leaf_type(path, self.translation.stage), "how": v.how,
                         "storage": "uniform" if PATH_RE.match(path).group(1) in UNIFORMS else "in",
                         "value": [float(x) for x in np.float32(v.value)] if v.value.size > 1
                         else float(np.float32(v.value[0])),
                         "note": f"feeds {', '.join(feeds)}" if feeds else "not read by the shader"}
        return out

    def to_json(self) -> dict:
        """{"version": the shader's #version (null: none), "translated": [{name, became, kind, lines}]}."""
        return {"version": self.translation.version, "translated": self.translation.summary()}
