"""Every command the README and the documentation site show runs as written from the repository's root,
and succeeds (or exits as its comment says: `# exits 1`)."""

from __future__ import annotations

import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest
from click.testing import CliRunner

from shaderdbg.cli import cli

ROOT = Path(__file__).parent.parent.parent
DOCS = ROOT / "docs"
#: shown in the README, not run here: the whole bench takes over a minute (its parts run: --quick, --size);
#: checking every bundled shader is what test_check.py's test_check_everything_json_passes_and_is_consistent does
LONG = {"shaderdbg bench": "the whole bench runs for over a minute",
        "shaderdbg check": "run by test_check.py::test_check_everything_json_passes_and_is_consistent"}
#: a command's comment that says it fails on purpose: `shaderdbg check bad.frag --against x   # exits 1`
_EXITS = re.compile(r"#.*\bexits (\d)\b")


def site_pages() -> list[Path]:
    """The README, then the site's pages in mkdocs.yml's nav order, then any page the nav does not list
    (by path): the order a reader meets them in, and the order the commands run in (the copies that
    `shaderdbg new` makes are used further down)."""
    nav = re.findall(r"^\s*-\s+(?:[^:\n]+:\s+)?([\w/.-]+\.md)\s*$", (ROOT / "mkdocs.yml").read_text(), re.M)
    listed = [DOCS / p for p in nav]
    rest = sorted(p for p in DOCS.rglob("*.md") if p not in listed)
    return [ROOT / "README.md", *listed, *rest]


def sh_commands(text: str, sessions: bool = False) -> list[str]:
    """The shaderdbg command lines of a page's ```sh blocks, continuation lines joined, in order (a line's
    `a && b` counted as its commands: the Quick start's main job ends its install line).

    Args:
        sessions: the commands of shell sessions instead: blocks with pipes, redirections, `&`, `$(…)`
            or `cd` (a page's walk-through at a prompt, run as a whole or not at all), and servers
            (`serve`, `dap`), which run until stopped.
    """
    out, block = [], None
    for line in text.splitlines() + ["```"]:
        if line.startswith("```"):
            if block is not None:
                session = any(_is_shell(c) for c in block)
                for c in (part.strip() for c in block for part in (c.split(" && ") if "#" not in c else [c])):
                    server = c.split()[1:2] in (["serve"], ["dap"]) if c.startswith("shaderdbg ") else False
                    if c.startswith("shaderdbg ") and (session or server) == sessions:
                        out.append(c)
            block = [] if line.strip() == "```sh" and block is None else None
            continue
        if block is None:
            continue
        if block and block[-1].endswith("\\"):
            block[-1] = block[-1][:-1] + " " + line.strip()
        else:
            block.append(line.strip())
    return out


def _is_shell(line: str) -> bool:
    """Whether a line needs a shell (a pipe, a redirection, `;`, a background `&`, a `cd`), quotes and
    comments aside: `&&` between commands does not."""
    lexer = shlex.shlex(line, posix=True, punctuation_chars=True)
    lexer.commenters = "#"
    try:
        tokens = list(lexer)
    except ValueError:
        return True
    return tokens[:1] == ["cd"] or any(t != "&&" and set(t) <= set("();<>|&") for t in tokens)


def site_commands() -> list[tuple[str, str]]:
    """(page, command) for every shaderdbg command on the site, in reading order."""
    return [(p.relative_to(ROOT).as_posix(), c) for p in site_pages() for c in sh_commands(p.read_text())]


COMMANDS = site_commands()


@pytest.fixture(scope="module")
def root_copy(tmp_path_factory):
    """The repository's root as the reader sees it (its files linked), in a folder the examples may
    write their images, CSVs and copies into; shared, in reading order."""
    folder = tmp_path_factory.mktemp("readme")
    for entry in ROOT.iterdir():
        if not entry.name.startswith("."):
            (folder / entry.name).symlink_to(entry)
    return folder


def test_sessions_and_servers_are_few_and_run_by_hand():
    """A shell session or a server on the site is shown, not run here: the site says what it prints."""
    shown = [c for p in site_pages() for c in sh_commands(p.read_text(), sessions=True)]
    assert len(shown) < len(COMMANDS) / 4, shown


def test_the_site_shows_many_commands_the_readme_its_main_job():
    pages = {page for page, _ in COMMANDS}
    assert len(COMMANDS) > 60 and {"docs/tutorial.md", "docs/how-to/check.md", "docs/reference/trace.md"} <= pages
    assert ["shaderdbg", "inspect", "diffuse"] in [shlex.split(c, comments=True) for c in
                                                   sh_commands((ROOT / "README.md").read_text())]


def test_ci_runs_exactly_the_readmes_commands():
    """.ci/run is the README's Quick start and Development commands, as typed (comments aside)."""
    readme = (ROOT / "README.md").read_text()
    blocks = re.findall(r"^```sh\n(.*?)^```", readme, re.S | re.M)
    typed = [line.split("  #")[0].strip() for block in blocks for line in block.splitlines() if line.strip()]
    ci = [line.strip() for line in (ROOT / ".ci" / "run").read_text().splitlines()
          if line.strip() and not line.lstrip().startswith("#")]
    assert [line for line in ci if line in typed] == typed, (typed, ci)
    assert "mkdocs build --strict" in typed and "pytest" in typed


@pytest.mark.parametrize("page, command", COMMANDS,
                         ids=[f"{i:03d}-{Path(p).stem}-{c.split()[1]}" for i, (p, c) in enumerate(COMMANDS)])
def test_a_site_example_runs_as_written(gl, root_copy, monkeypatch, page, command):
    """Run in reading order (the copies that `shaderdbg new` makes are used further down)."""
    args = shlex.split(command, comments=True)
    if " ".join(args) in LONG:
        pytest.skip(LONG[" ".join(args)])
    expected = int(_EXITS.search(command).group(1)) if _EXITS.search(command) else 0
    monkeypatch.chdir(root_copy)
    if "--renderer" in args:       # a second renderer needs a process of its own
        out = subprocess.run([sys.executable, "-m", "shaderdbg", *args[1:]], capture_output=True, text=True,
                             timeout=300)
        code, err = out.returncode, out.stderr
    else:
        result = CliRunner().invoke(cli, args[1:], catch_exceptions=False)
        code, err = result.exit_code, result.stderr
    assert code == expected, f"{page}: {command}\n{err}"
