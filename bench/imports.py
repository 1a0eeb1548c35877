"""The package's import graph: cycles, imports inside functions, module sizes (for the layout's figures).

    python bench/imports.py
"""

from __future__ import annotations

import ast
from pathlib import Path

import grimp

ROOT = Path(__file__).resolve().parent.parent / "shaderdbg"


def cycles(graph) -> list[list[str]]:
    """Strongly connected components of more than one module (Tarjan, iterative)."""
    index, low, on, stack, out, counter = {}, {}, set(), [], [], 0
    for root in sorted(graph.modules):
        if root in index:
            continue
        work = [(root, iter(sorted(graph.find_modules_directly_imported_by(root))))]
        index[root] = low[root] = counter; counter += 1; stack.append(root); on.add(root)
        while work:
            v, it = work[-1]
            w = next(it, None)
            if w is not None:
                if w not in index:
                    index[w] = low[w] = counter; counter += 1; stack.append(w); on.add(w)
                    work.append((w, iter(sorted(graph.find_modules_directly_imported_by(w)))))
                elif w in on:
                    low[v] = min(low[v], index[w])
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[v])
            if low[v] == index[v]:
                comp = []
                while True:
                    w = stack.pop(); on.discard(w); comp.append(w)
                    if w == v:
                        break
                if len(comp) > 1:
                    out.append(sorted(comp))
    return out


def function_imports() -> list[str]:
    """Every import statement inside a function body, as path:line."""
    found = []
    for path in sorted(ROOT.rglob("*.py")):
        tree = ast.parse(path.read_text())
        top = {id(n) for n in tree.body}
        top |= {id(m) for n in tree.body if isinstance(n, ast.If) for m in ast.walk(n)}   # TYPE_CHECKING
        for node in ast.walk(tree):
            if isinstance(node, (ast.Import, ast.ImportFrom)) and id(node) not in top:
                found.append(f"{path.relative_to(ROOT.parent)}:{node.lineno}")
    return found


def main() -> None:
    graph = grimp.build_graph("shaderdbg", exclude_type_checking_imports=True)
    found = cycles(graph)
    print(f"cycles: {len(found)}")
    for comp in found:
        print("  " + " <-> ".join(comp))
    nested = function_imports()
    print(f"imports inside functions: {len(nested)}")
    for line in nested:
        print("  " + line)
    print("lines per module:")
    for path in sorted(ROOT.rglob("*.py")):
        print(f"  {len(path.read_text().splitlines()):5d}  {path.relative_to(ROOT.parent)}")


if __name__ == "__main__":
    main()
