"""A shader loaded: its source, its parse, its legacy or dialect translation and its default scene."""

from __future__ import annotations

import dataclasses
import functools
import re
import warnings
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

from .. import dialects, legacy, resources
from ..errors import Note, UsageError
from ..preprocess import Preprocessed, preprocess
from ..scene.file import parse_scene
from ..scene.spec import SceneSpec
from ..syntax.model import ShaderInfo


@dataclass
class Shader:
    """A shader as loaded: its name, text and parse.

    ``source`` is the user's text (shown); ``compiled`` what the compiler sees, line for line the
    user's (macros expanded, the branches of #if compiled: ``preprocess``); ``info`` is its parse.
    """

    name: str
    source: str
    info: ShaderInfo
    bundled: bool
    legacy: "legacy.Translation | None" = None    # a GLSL 1.x shader's translation (info is its parse)
    dialect: "dialects.Dialect | None" = None     # a GLSL ES, Shadertoy or Vulkan shader's translation
    preprocessed: Preprocessed | None = None      # None: compiled as the source is

    @property
    def compiled(self) -> str:
        """The user's shader as the compiler sees it, before any translation."""
        return self.preprocessed.text if self.preprocessed else self.source

    @property
    def preamble(self) -> str:
        """What goes before the compiled source (a #version for a shader without one)."""
        return self.legacy.preamble if self.legacy else self.dialect.preamble if self.dialect else ""

    @property
    def program_source(self) -> str:
        """The shader as compiled, not instrumented: the preamble and the translated source."""
        return self.preamble + (self.legacy.source if self.legacy else self.dialect.source if self.dialect
                                else self.compiled)

    @property
    def default_scene(self) -> SceneSpec:
        """A bundled shader's own scene (``<name>.toml`` beside it); empty otherwise."""
        if not self.bundled:
            return SceneSpec()
        return _bundled_scene(self.name)


@functools.cache
def _bundled_scene_file(name: str):
    """A bundled shader's scene file: its spec, and a pair's vertex stage and mesh (``scene.file.SceneFile``)."""
    return parse_scene(resources.bundled_text(f"{name}.toml") or "", f"{name}.toml", resources.bundled_folder())


def _bundled_scene(name: str) -> SceneSpec:
    return _bundled_scene_file(name).spec


def load(shader: str | Path | Shader, stage: str | None = None,
         driver: Callable[[str, str, str], bool] | None = None) -> Shader:
    """A shader by path or bundled name (see ``resources.load_shader``).

    A file is read again at every call (it may have been edited); a bundled shader once.

    Args:
        shader: a path, a bundled shader's name, or a loaded Shader (returned as it is).
        stage: "vertex" or "fragment" (a legacy shader is translated for it); None: a
            ``.vert`` file is a vertex shader, anything else a fragment shader.
        driver: (stage, #version line, macro) -> whether the driver defines that extension's
            macro; asked only about those a conditional of the shader tests. None: such a
            conditional is left for the driver (both branches parsed).
    """
    if isinstance(shader, Shader):
        return shader
    name, source, bundled = resources.load_shader(shader, stage)
    stage = stage or ("vertex" if name.endswith(".vert") else "fragment")
    pre = preprocess(source, name, stage)
    if pre.undecided and driver is not None:
        version = next((line for line in pre.text.splitlines() if _VERSION_LINE.match(line)), "")
        pre = preprocess(source, name, stage, tuple((m, driver(stage, version, m)) for m in pre.undecided))
    _no_includes(name, pre.text)      # one in a branch left out is not the driver's
    for note in pre.notes:
        warnings.warn(note, Note, stacklevel=2)
    info, translation, dialect = dialects.parsed(pre.text, name, stage)
    return Shader(name, pre.user, _shown(info, pre), bundled, translation, dialect, pre)


def _shown(info: ShaderInfo, pre: Preprocessed | None) -> ShaderInfo:
    """A parse of the compiled text that shows the user's lines as written."""
    return dataclasses.replace(info, shown=pre.user) if pre is not None and pre.changed else info


def user_columns(watch, sh: Shader):
    """A hazard plan whose sites stand at the user's line and column (a site in a macro's
    replacement at the macro's name, in its argument at the argument's text)."""
    if sh.preprocessed is None or not sh.preprocessed.map.changed:
        return watch
    where = sh.preprocessed.map.position
    watch.sites = [dataclasses.replace(s, **dict(zip(("line", "column"), where(s.line, s.column))))
                   for s in watch.sites]
    return watch


def specialized(sh: Shader, spec: SceneSpec) -> tuple[Shader, SceneSpec, "dialects.DialectState | None"]:
    """A dialect shader with its specialization constants as given and its dialect's inputs held."""
    if sh.dialect is None:
        return sh, spec, None
    d, spec, chosen = dialects.prepare(sh.dialect, spec)
    if d is not sh.dialect:
        sh = dataclasses.replace(sh, info=_shown(dialects.reparse(d), sh.preprocessed), dialect=d)
    return sh, spec, chosen


_VERSION_LINE = re.compile(r"[ \t]*#[ \t]*version\b")

#: anywhere on a line, as moderngl looks for includes (even in a comment it would fail on one)
_INCLUDE_RE = re.compile(r"#[ \t]*include\b[^\n]*")


def _no_includes(name: str, source: str) -> None:
    """An ``#include`` is not resolved: say so at its line (the driver would need the file).

    Raises:
        UsageError: naming the line.
    """
    m = _INCLUDE_RE.search(source)
    if m is not None:
        line = source.count("\n", 0, m.start()) + 1
        raise UsageError(f"{name}:{line}: '{m.group(0).strip()}': shaderdbg does not resolve #include; "
                         f"paste the included file's text in its place.")


def _linked(sh: Shader | None, vsh: Shader) -> tuple[Shader | None, Shader]:
    """Two legacy stages with the built-in arrays they share declared at one size (else they do not link)."""
    sizes = legacy.link_sizes(sh.legacy if sh else None, vsh.legacy)
    if not sizes:
        return sh, vsh

    def again(s: Shader) -> Shader:
        info, translation = legacy.parsed(s.dialect.source if s.dialect else s.compiled, s.name, s.legacy.stage, sizes)
        return dataclasses.replace(s, info=_shown(info, s.preprocessed), legacy=translation)
    return again(sh), again(vsh)
