"""Where each method fails: every encoding through the value regimes, and scenes that break Blinn-Phong's maths on purpose."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .. import resources
from ..compare.paper import Inputs, evaluate
from ..compare.verdict import ulp_distance
from ..decode.encodings import ENCODINGS, Flag
from ..pipeline.inspector import Inspector, default_inspector
from ..pipeline.shader import Shader
from ..syntax.tree import parse

#: the value regimes, as float32 bit patterns (so NaN payloads and subnormals are exact)
REGIMES: tuple[tuple[str, int], ...] = (
    ("0.25 (inside [0, 1])", 0x3E800000),
    # 0.33·255 = 84.15: off the 1/255 grid and far from a rounding tie (0.3·255 = 76.5 is one)
    ("0.33 (inside, off the 1/255 grid)", int(np.float32(0.33).view(np.uint32))),
    ("-0.5 (negative)", 0xBF000000),
    ("1.2 (above 1)", int(np.float32(1.2).view(np.uint32))),
    ("65504 (half's largest)", 0x477FE000),
    ("70000 (beyond half)", int(np.float32(70000).view(np.uint32))),
    ("3.4e38 (float32's largest)", 0x7F7FFFFF),
    ("1e-30", int(np.float32(1e-30).view(np.uint32))),
    ("1e-40 (subnormal)", 0x000116C2),
    ("1.4e-45 (smallest subnormal)", 0x00000001),
    ("+0", 0x00000000),
    ("-0", 0x80000000),
    ("+Inf", 0x7F800000),
    ("-Inf", 0xFF800000),
    ("NaN, payload 0x123", 0x7FC00123),
)


@dataclass
class RegimeResult:
    """One regime through one encoding.

    Attributes:
        verdict: "exact" (the same bits), "within promise", "flagged", or "SILENT" (the
            promise broke and nothing said so: a bug in shaderdbg).
    """

    regime: str
    encoding: str
    expected: np.float32
    got: np.float32
    got_bits: int
    flags: list[str]
    verdict: str


#: the matrix's column for a value held at mediump on a 16-bit GPU (``--precision mediump=fp16``, float32 out)
MEDIUMP = "mediump=fp16"


def encoding_matrix(inspector: Inspector | None = None, encodings=None) -> list[RegimeResult]:
    """Send every regime through every encoding (rgba8 with its default range 0:1), and through
    a mediump variable on a 16-bit GPU (``MEDIUMP``: read back as float32).

    Args:
        inspector: the Inspector to use (default: the shared one).
        encodings: names (``MEDIUMP`` among them); default all, and ``MEDIUMP``.

    Returns:
        One RegimeResult per (encoding, regime), encodings in order. ``MEDIUMP``'s verdict is
        "exact", "as fp16" (numpy's float16 of the value, NaN for NaN) or "SILENT".
    """
    inspector = inspector or default_inspector()
    source = resources.glsl("stability_values")
    shader = Shader("<regimes>", source, parse(source), False)
    patterns = [p for _, p in REGIMES]
    expected = np.array(patterns, np.uint32).view(np.float32)
    out = []
    given = {"u_bits": patterns + [0] * (16 - len(patterns))}
    for name in encodings or [*ENCODINGS, MEDIUMP]:
        if name == MEDIUMP:
            out += _mediump_column(inspector, shader, given, expected, patterns)
            continue
        insp = inspector.inspect(shader, "value", set=given, size=(len(patterns), 1), encoding=name)
        got, bits, codes = insp.values[0, :, 0], insp.frame.bits[0, :, 0], insp.frame.flags[0, :, 0]
        holds = insp.encoding.holds(expected, got)
        for i, (regime, _) in enumerate(REGIMES):
            flags = [Flag(int(codes[i])).label] if codes[i] else []
            if int(bits[i]) == patterns[i]:
                verdict = "exact"
            elif flags:
                verdict = "flagged"
            else:
                verdict = "within promise" if holds[i] else "SILENT"
            out.append(RegimeResult(regime, name, expected[i], got[i], int(bits[i]), flags, verdict))
    return out


def _mediump_column(inspector: Inspector, shader: Shader, given: dict, expected: np.ndarray,
                    patterns: list[int]) -> list[RegimeResult]:
    insp = inspector.inspect(shader, "value", set=given, size=(len(patterns), 1), precision=MEDIUMP)
    got, bits = insp.values[0, :, 0], insp.frame.bits[0, :, 0]
    with np.errstate(over="ignore"):
        fp16 = expected.astype(np.float16).astype(np.float32)
    out = []
    for i, (regime, _) in enumerate(REGIMES):
        same = np.isnan(fp16[i]) and np.isnan(got[i]) or fp16[i].view(np.uint32) == got[i].view(np.uint32)
        verdict = "exact" if int(bits[i]) == patterns[i] else "as fp16" if same else "SILENT"
        out.append(RegimeResult(regime, MEDIUMP, expected[i], got[i], int(bits[i]), [], verdict))
    return out


# -- Blinn-Phong scenes that break its maths on purpose --------------------------------

@dataclass(frozen=True)
class HazardScene:
    """A scene for the bundled blinn_phong shader, chosen to hit one hazard."""

    name: str
    set: dict
    variables: tuple[str, ...]
    size: tuple[int, int] = (1, 1)


SCENES: tuple[HazardScene, ...] = (
    HazardScene("zero normal", {"v_normal": "0,0,0", "v_position": "0,0,0"}, ("normal", "n_dot_l", "color")),
    HazardScene("half vector when L = -V", {"v_normal": "0,0,1", "v_position": "0,0,0",
                                            "u_light_position": "0,0,1", "u_eye_position": "0,0,-1"},
                ("half_vector", "n_dot_h", "spec_power", "color")),
    HazardScene("light at the surface point", {"v_normal": "0,0,1", "v_position": "1,1,0",
                                               "u_light_position": "1,1,0"}, ("light_dir", "n_dot_l", "color")),
    HazardScene("grazing light, N·L = 0", {"v_normal": "0,0,1", "v_position": "0,0,0",
                                           "u_light_position": "1,0,0"}, ("n_dot_l", "diffuse", "spec_power")),
    # L = (0.6, 0, 0.8), V = (0.6, 0, -0.8): H = (1, 0, 0) ⟂ N while N·L = 0.8 > 0
    HazardScene("pow(0, 0): N·H = 0, shininess 0", {"v_normal": "0,0,1", "v_position": "0,0,0",
                                                   "u_light_position": "3,0,4", "u_eye_position": "3,0,-4",
                                                   "u_shininess": 0}, ("n_dot_h", "spec_power", "specular")),
    HazardScene("shininess 0 over the default scene", {"u_shininess": 0}, ("spec_power",), (16, 16)),
    # V = (0, 0, -1): H ∝ (0.6, 0, -0.2), so N·H < 0; max(·, 0) keeps pow's base at 0
    HazardScene("negative base to pow: N·H < 0", {"v_normal": "0,0,1", "v_position": "0,0,0",
                                                 "u_light_position": "3,0,4", "u_eye_position": "0,0,-5"},
                ("n_dot_h", "spec_power")),
    HazardScene("shininess -1 at N·H = 0: pow(0, -1)", {"v_normal": "0,0,1", "v_position": "0,0,0",
                                                       "u_light_position": "3,0,4", "u_eye_position": "3,0,-4",
                                                       "u_shininess": -1}, ("spec_power", "color")),
)


@dataclass
class SceneResult:
    """One scene: each variable's GPU value beside the paper's, and the hazards that fired.

    Attributes:
        values: {"variable", "pixel" [x, y], "gpu", "paper" (lists), "bound" (the paper's error
            bound at the pixel), "within" (the GPU within that bound at every pixel; a NaN only
            matches a NaN), "max_ulp" (over the frame)}.
        hazards: {"line", "call", "kind", "count"} of each site that fired.
    """

    scene: HazardScene
    values: list[dict] = field(default_factory=list)
    hazards: list[dict] = field(default_factory=list)


def shading_scenes(inspector: Inspector | None = None, scenes=SCENES) -> list[SceneResult]:
    """Run each scene on the bundled blinn_phong shader with the hazard map on.

    Returns:
        One SceneResult per scene; "paper" is ``shaderdbg.compare.paper``'s blinn_phong, and "bound" its
        bound on the GPU's error there (inf where GLSL leaves the result undefined).
    """
    inspector = inspector or default_inspector()
    out = []
    for scene in scenes:
        result = SceneResult(scene)
        for i, variable in enumerate(scene.variables):
            insp = inspector.inspect("blinn_phong", variable, set=scene.set, size=scene.size, hazards=i == 0)
            if i == 0:
                fired = [s for s in insp.hazards.sites if insp.hazards.count(s)]
                result.hazards = [{"line": s.line, "call": s.variable + " =" if s.variable else s.call,
                                   "kind": s.kind, "count": insp.hazards.count(s)} for s in fired]
                ys, xs = np.nonzero(insp.hazards.any)
                pixel = (int(xs[0]), int(ys[0])) if len(xs) else (0, 0)
            on_paper = evaluate("blinn_phong", Inputs.of_inspection(insp)).runs(variable)[-1].value
            paper = on_paper.value.astype(np.float32)
            bound = np.broadcast_to(on_paper.err, paper.shape[:2])
            x, y = pixel
            result.values.append({"variable": variable, "pixel": [x, y],
                                  "gpu": insp.values[y, x].tolist(), "paper": paper[y, x].tolist(),
                                  "bound": float(bound[y, x]), "within": _within(insp.values, on_paper.value, bound),
                                  "max_ulp": float(ulp_distance(insp.values, paper).max())})
        out.append(result)
    return out


def _within(gpu: np.ndarray, paper: np.ndarray, bound: np.ndarray) -> bool:
    with np.errstate(invalid="ignore"):
        gap = np.linalg.norm(gpu.astype(np.float64) - paper, axis=-1)
        both_nan = np.isnan(gpu).all(-1) & np.isnan(paper).all(-1)
        return bool(np.all(both_nan | (gap <= bound)))
