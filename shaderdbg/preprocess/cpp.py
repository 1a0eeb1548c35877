"""The GLSL preprocessor: pcpp's C99 preprocessor with GLSL's rules (its predefined macros, #version,
#extension and #pragma passed to the driver, #error at its line, #line and __LINE__ / __FILE__ as GLSL
counts them)."""

from __future__ import annotations

import copy
import re
from dataclasses import dataclass, field

import pcpp

#: a #version line (it must come first; read before preprocessing, as the driver does)
VERSION_RE = re.compile(r"\A(?:[ \t\r]*(?://[^\n]*)?\n|[ \t]*/\*.*?\*/)*[ \t]*#[ \t]*version[ \t]+(\d+)(?:[ \t]+(\w+))?",
                        re.S)
#: what the compiler defines by the shader's version and profile (``predefined``), never the driver's extensions
PROFILE_MACROS = frozenset({"GL_ES", "GL_core_profile", "GL_compatibility_profile", "GL_FRAGMENT_PRECISION_HIGH"})

#: a #version line anywhere
ANY_VERSION_RE = re.compile(r"^[ \t]*#[ \t]*version\b", re.M)


@dataclass
class Run:
    """What one preprocessing run saw.

    Attributes:
        tokens: the output tokens (pcpp's), in order.
        errors: (the user's line, message) for each malformed directive or macro use.
        lines: (the physical line of a ``#line``, the number it gives the next line, its source number).
        undecided: (line, name) of each extension macro a conditional asks about that nobody has
            said the driver has or lacks: the conditional is left for the driver.
    """

    tokens: list = field(default_factory=list)
    errors: list[tuple[int, str]] = field(default_factory=list)
    lines: list[tuple[int, int, int]] = field(default_factory=list)
    undecided: list[tuple[int, str]] = field(default_factory=list)


def predefined(source: str, stage: str) -> dict[str, str]:
    """The macros a GLSL compiler defines for this shader: ``__VERSION__``, ``GL_ES`` and the profile's.

    Args:
        source: the shader's text (its ``#version`` line read as the driver reads it).
        stage: "fragment" or "vertex".

    Returns:
        Macro name -> its replacement text.
    """
    m = VERSION_RE.match(source)
    version, profile = (int(m.group(1)), m.group(2) or "") if m else (None, "")
    shadertoy = m is None and re.search(r"\bmainImage\s*\(", source) is not None
    es = profile == "es" or version == 100 or shadertoy
    out = {"__VERSION__": str(300 if shadertoy else version or 110)}
    if shadertoy:
        out["HW_PERFORMANCE"] = "1"      # Shadertoy's own (1: a fast device), as its dialect's preamble says
    if es:
        out["GL_ES"] = "1"
        if stage == "fragment":
            out["GL_FRAGMENT_PRECISION_HIGH"] = "1"
    elif version is not None and version >= 150:
        out["GL_compatibility_profile" if profile == "compatibility" else "GL_core_profile"] = "1"
    return out


class _GLSL(pcpp.Preprocessor):
    """pcpp told GLSL's rules through its hooks."""

    def __init__(self, run: Run, macros: dict[str, str], absent: frozenset[str]):
        super().__init__()
        self.run, self.absent, self.es = run, absent | PROFILE_MACROS, "GL_ES" in macros
        self.builtin = {*macros, "__LINE__", "__FILE__"}
        self.elses: list[bool] = []      # per open #if: whether its #else was seen
        self.line_directive = None
        self.expand_linemacro = False      # __LINE__ and __FILE__ follow #line: counted afterwards
        self.expand_filemacro = False
        self.expand_countermacro = False
        for name in ("__DATE__", "__TIME__", "__PCPP__"):
            self.undef(name)
        for name, value in macros.items():
            self.define(f"{name} {value}")

    def on_error(self, file, line, msg):
        self.run.errors.append((line, msg))

    def on_comment(self, tok):
        return True      # kept: a block comment holds its lines

    def on_unknown_macro_in_defined_expr(self, tok):
        if tok.value in ("__LINE__", "__FILE__"):
            return True
        if tok.value.startswith("GL_") and tok.value not in self.absent:   # an extension's: the driver knows
            self.run.undecided.append((tok.lineno, tok.value))
            return None
        return False

    def on_unknown_macro_in_expr(self, ident):
        if ident == "__LINE__" and self.lastdirective is not None:
            return logical_line(self.run.lines, self.lastdirective.lineno)[0]
        if ident == "__FILE__" and self.lastdirective is not None:
            return logical_line(self.run.lines, self.lastdirective.lineno)[1]
        line = self.lastdirective.lineno if self.lastdirective else 0
        if ident.startswith("GL_") and ident not in self.absent:
            self.run.undecided.append((line, ident))
            return None
        if self.es and not ident.startswith("GL_"):
            self.on_error("", line, f"undefined macro {ident} in an expression (illegal for GLSL ES)")
        return 0

    def define(self, tokens):
        """A #define, with GLSL's checks: no GL_ names, no redefinition with another replacement."""
        if isinstance(tokens, str):        # a predefined macro
            return super().define(tokens)
        # a comment is no part of a replacement (`#define k 1.0 // km` expands to `1.0`): it would
        # comment out the rest of the line the macro is used on
        tokens = [t for t in tokens if t.type not in ("CPP_COMMENT1", "CPP_COMMENT2")]
        name = tokens[0].value if tokens else ""
        before = self.macros.get(name)
        if name.startswith("GL_"):
            return self.on_error("", tokens[0].lineno, f"macro names beginning with GL_ are reserved: '{name}'")
        if name in self.builtin:
            return self.on_error("", tokens[0].lineno, f"built-in macro names cannot be redefined: '{name}'")
        if any(t.type == "CPP_POUND" for t in tokens[1:]):
            return self.on_error("", tokens[0].lineno, f"'#' in the replacement of {name}: GLSL has no "
                                 f"stringizing operator")
        super().define(tokens)
        after = self.macros.get(name)
        if before is not None and after is not None and _shape(before) != _shape(after):
            self.on_error("", tokens[0].lineno, f"macro {name} redefined with another replacement "
                          f"(first defined at line {before.lineno})")

    def on_directive_handle(self, directive, toks, ifpassthru, precedingtoks):
        """The #if structure GLSL requires and pcpp does not check: no #elif or #else after #else."""
        name = directive.value
        if name in ("if", "ifdef", "ifndef"):
            self.elses.append(False)
        elif name in ("elif", "else") and self.elses:
            if self.elses[-1]:
                self.on_error("", directive.lineno, f"#{name} after #else")
            self.elses[-1] = self.elses[-1] or name == "else"
        elif name == "endif" and self.elses:
            self.elses.pop()
        return super().on_directive_handle(directive, toks, ifpassthru, precedingtoks)

    def undef(self, tokens):
        if not isinstance(tokens, str) and tokens and str(tokens[0].value).startswith("GL_"):
            return self.on_error("", tokens[0].lineno, f"built-in macro names cannot be undefined: '{tokens[0].value}'")
        return super().undef(tokens)

    def include(self, tokens, original_line):
        """An #include in a branch compiled is handed on as written (shaderdbg reads no other file)."""
        raise pcpp.OutputDirective(pcpp.Action.IgnoreAndPassThrough)
        yield      # a generator, as pcpp's own

    def on_directive_unknown(self, directive, toks, ifpassthru, precedingtoks):
        if directive.value == "line":
            words = [t.value for t in self.expand_macros([copy.copy(t) for t in toks]) if t.type not in self.t_WS]
            try:
                number = int(words[0].rstrip("uU"), 0)
                string = int(words[1].rstrip("uU"), 0) if len(words) > 1 else logical_line(
                    self.run.lines, directive.lineno)[1]
            except (IndexError, ValueError):
                self.on_error(directive.source, directive.lineno, f"#line takes a line number (and a source "
                              f"string number), not '{' '.join(words)}'")
                return True
            self.run.lines.append((directive.lineno, number, string))
            return True
        if directive.value == "error" and not ifpassthru:   # in a branch compiled: its message, at its line
            self.run.errors.append((directive.lineno, "#error " + "".join(str(t.value) for t in toks).strip()))
            return True
        return None     # #version, #extension, #pragma and the unknown: as written, for the driver


def _shape(macro) -> tuple:
    """What makes two definitions of a macro the same: its parameters and its replacement's tokens."""
    return (tuple(macro.arglist or ()) if macro.arglist is not None else None,
            tuple(str(t.value) for t in macro.value if t.type not in ("CPP_WS", "CPP_LINECONT")))


def run(text: str, macros: dict[str, str], absent: frozenset[str] = frozenset()) -> Run:
    """Preprocess `text` (lines already without trailing blanks, joined by newlines).

    Args:
        text: the shader's text, as pcpp is to lex it.
        macros: the predefined macros (``predefined``, and the extensions the driver has).
        absent: extension macros the driver does not define.

    Returns:
        The Run: output tokens, errors, #line directives.
    """
    out = Run()
    pp = _GLSL(out, macros, absent)
    out.tokens = list(pp.parsegen(text, "<shader>", "<shader>"))
    return out


def logical_line(lines: list[tuple[int, int, int]], physical: int) -> tuple[int, int]:
    """A physical line's number and source string number as ``#line`` directives before it set them.

    Args:
        lines: the Run's #line directives, in order.
        physical: the user's line (1-based).

    Returns:
        (__LINE__, __FILE__) there.
    """
    number, string = physical, 0
    for at, n, s in lines:
        if at < physical:
            number, string = n + (physical - at - 1), s
    return number, string
