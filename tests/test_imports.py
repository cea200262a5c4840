"""The package's modules import downward only: no circle, at module level or in a function.

A circle kept from failing by an import inside a function is still a circle: the modules in it
cannot be understood, tested or moved apart. The graph is read from the sources with ``ast``
(every ``import`` and ``from ... import``, relative ones resolved, wherever they stand).
"""

from pathlib import Path

import yielding
from yielding.imports import import_graph

PACKAGE = Path(yielding.__file__).parent


def circles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected parts of ``graph`` of more than one module (Tarjan), each sorted."""
    index, low, stack, on, out = {}, {}, [], set(), []

    def visit(node):
        index[node] = low[node] = len(index)
        stack.append(node)
        on.add(node)
        for nxt in sorted(graph.get(node, ())):
            if nxt not in index:
                visit(nxt)
                low[node] = min(low[node], low[nxt])
            elif nxt in on:
                low[node] = min(low[node], index[nxt])
        if low[node] == index[node]:
            part = []
            while not part or part[-1] != node:
                part.append(stack.pop())
                on.discard(part[-1])
            if len(part) > 1:
                out.append(sorted(part))

    for node in sorted(graph):
        if node not in index:
            visit(node)
    return sorted(out)


def test_the_finder_finds_a_circle_kept_in_a_function(tmp_path):
    """One module importing another at module level and the other the first inside a function:
    a circle; a parent package importing its submodule, and the submodule a sibling, are not."""
    pkg = tmp_path / "pkg"
    (pkg / "sub").mkdir(parents=True)
    (pkg / "__init__.py").write_text("from .sub import b\n")
    (pkg / "sub" / "__init__.py").write_text("")
    (pkg / "a.py").write_text("from .sub.b import g\n")
    (pkg / "sub" / "b.py").write_text("from . import c\n\n\ndef g():\n    from ..a import f\n")
    (pkg / "sub" / "c.py").write_text("import pkg.sub\n")
    assert circles(import_graph(pkg)) == [["pkg.a", "pkg.sub.b"]]
    (pkg / "sub" / "b.py").write_text("from . import c\n")
    assert circles(import_graph(pkg)) == []


def test_the_package_imports_downward_only():
    found = circles(import_graph(PACKAGE))
    assert not found, "import circles: " + "; ".join(" <-> ".join(part) for part in found)


MAX_LINES = 400  # a module longer than this holds more than one idea


def test_no_module_is_over_the_line_limit():
    long = {
        str(p.relative_to(PACKAGE)): n
        for p in PACKAGE.rglob("*.py")
        if (n := len(p.read_text().splitlines())) > MAX_LINES
    }
    assert not long, f"modules over {MAX_LINES} lines (split them by idea): {long}"
