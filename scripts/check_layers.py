"""The include graph between the folders (layers) of the C++ code, and a check that it has no cycle.

A file in folder A (cpp/include/crutchgait/A/... or cpp/src/A/...) that includes "crutchgait/B/..." gives the
edge A -> B. Subfolders count as their top folder (crutchgait/gait/actuation/... is gait); a header directly
in cpp/include/crutchgait (an umbrella header such as multibody.hpp, or user_error.hpp) and a source directly
in cpp/src count as the folder of their name without extension. Prints the graph, one folder a line; exits 1
and prints the cycle when there is one.

    python scripts/check_layers.py [REPOSITORY_ROOT]
"""

import re
import sys
from pathlib import Path

INCLUDE = re.compile(r'^\s*#\s*include\s*"crutchgait/([^"]+)"', re.MULTILINE)
SOURCE_SUFFIXES = {".hpp", ".h", ".cpp", ".cc"}


def folder_of(relative: Path) -> str:
    """The layer of a path relative to cpp/include/crutchgait or cpp/src (or of an include's target)."""
    first = relative.parts[0]
    return first if len(relative.parts) > 1 else Path(first).stem


def source_files(root: Path):
    """(folder, file) for every C++ file under cpp/include/crutchgait and cpp/src."""
    for base in (root / "cpp" / "include" / "crutchgait", root / "cpp" / "src"):
        for path in sorted(base.rglob("*")):
            if path.suffix in SOURCE_SUFFIXES and path.is_file():
                yield folder_of(path.relative_to(base)), path


def include_graph(root: Path) -> dict[str, set[str]]:
    """folder -> folders it includes from (self-includes left out)."""
    graph: dict[str, set[str]] = {}
    for folder, path in source_files(root):
        targets = graph.setdefault(folder, set())
        for target in INCLUDE.findall(path.read_text(encoding="utf-8", errors="replace")):
            included = folder_of(Path(target))
            if included != folder:
                targets.add(included)
                graph.setdefault(included, set())
    return graph


def find_cycle(graph: dict[str, set[str]]) -> list[str] | None:
    """A cycle as [a, b, ..., a], or None (depth-first search, folders in sorted order)."""
    state: dict[str, str] = {}  # "open" while on the search path, "done" after
    path: list[str] = []

    def visit(node: str) -> list[str] | None:
        state[node] = "open"
        path.append(node)
        for nxt in sorted(graph[node]):
            if state.get(nxt) == "open":
                return path[path.index(nxt) :] + [nxt]
            if nxt not in state and (cycle := visit(nxt)):
                return cycle
        path.pop()
        state[node] = "done"
        return None

    for node in sorted(graph):
        if node not in state and (cycle := visit(node)):
            return cycle
    return None


def main(argv: list[str]) -> int:
    root = Path(argv[1]) if len(argv) > 1 else Path(__file__).resolve().parent.parent
    graph = include_graph(root)
    if not graph:
        print(f"no C++ files under {root}/cpp", file=sys.stderr)
        return 2
    for folder in sorted(graph):
        print(f"{folder} -> {', '.join(sorted(graph[folder])) or '(nothing)'}")
    cycle = find_cycle(graph)
    if cycle:
        print("cycle: " + " -> ".join(cycle), file=sys.stderr)
        return 1
    print("no cycle")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
