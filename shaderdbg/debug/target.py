"""What a debugging session runs: the shader, the pixel (or vertex) and the scene — one value that
every face builds and the engine traces from."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from pathlib import Path

from .. import resources
from ..errors import BadValue, ShaderDbgError


@dataclass(frozen=True)
class Target:
    """A pixel's run to debug, with the options ``shaderdbg trace`` takes.

    Attributes:
        shader: a file path or a bundled shader's name (None: a scene file names it).
        pixel: the fragment (x, y) in GL window coordinates (origin bottom-left); None: the frame's centre.
        vertex: with `vert`, a vertex index: debug the vertex shader's run for it instead of a pixel's.
        set: input or uniform path -> value, as ``--set`` takes them (``"0.25,0.5"``, ``[0.25, 0.5]``, ``2``).
        vary, vary_y: path -> "A:B", swept across x (y), as ``--vary``.
        textures: sampler -> image file.
        size: (W, H) or "WxH".
        scene: a scene file (TOML); what is given here wins over it.
        vert: the user's vertex shader, whose mesh the fragments are drawn on.
        renderer: "llvmpipe", "softpipe" or None (what EGL gives).
    """

    shader: str | None = None
    pixel: tuple[int, int] | None = None
    vertex: int | None = None
    set: dict = field(default_factory=dict)
    vary: dict = field(default_factory=dict)
    vary_y: dict = field(default_factory=dict)
    textures: dict = field(default_factory=dict)
    size: object = None
    scene: str | None = None
    vert: str | None = None
    renderer: str | None = None

    def __post_init__(self):
        if self.shader is None and self.scene is None and self.vert is None:
            raise BadValue("no shader given (name a shader file or a bundled shader).")
        if self.pixel is not None:
            try:
                x, y = (int(v) for v in self.pixel)
            except (TypeError, ValueError):
                raise BadValue(f"a pixel is two whole numbers [x, y] (got {self.pixel!r}).") from None
            if x < 0 or y < 0:
                raise BadValue(f"pixel ({x}, {y}) has a negative coordinate.")
            object.__setattr__(self, "pixel", (x, y))
        if self.vertex is not None and self.vert is None:
            raise BadValue("a vertex index needs a vertex shader (vert).")

    @property
    def stage(self) -> str:
        return "vertex" if self.vertex is not None else "fragment"

    def trace_options(self) -> dict:
        """The keywords of ``Inspector.trace`` (and of ``Inspector.inspect``, less `at`) for this target."""
        return {"set": dict(self.set), "vary": dict(self.vary), "vary_y": dict(self.vary_y),
                "textures": dict(self.textures), "size": self.size, "scene": self.scene, "vert": self.vert}

    def with_set(self, path: str, value) -> "Target":
        """This target with one more (or another) held value for an input or uniform."""
        return dataclasses.replace(self, set={**self.set, path: value})

    def source_path(self) -> Path | None:
        """The file the debugged shader's lines are in (a bundled shader's installed file), if any."""
        name = self.vert if self.vertex is not None else self.shader
        if name is None:
            return None
        path = Path(name)
        if path.is_file():
            return path.resolve()
        try:
            stage = "vertex" if self.vertex is not None else "fragment"
            shown, _, bundled = resources.load_shader(name, stage)
        except ShaderDbgError:
            return None
        if not bundled:
            return None
        files = resources.bundled_shaders()
        filename = f"{Path(shown).stem}.vert" if stage == "vertex" else files.get(Path(shown).stem)
        found = resources.bundled_folder() / filename if filename else None
        return found if found is not None and found.is_file() else None

    def watched_files(self) -> list[Path]:
        """The user's files whose saving restarts the session (shader, vertex shader, scene file)."""
        out = [Path(p).resolve() for p in (self.shader, self.vert, self.scene) if p and Path(p).is_file()]
        return list(dict.fromkeys(out))
