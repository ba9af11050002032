"""The layout rules of shared/DESIGN.md as functions a test can run (and break on purpose).

``import_violations(root)`` reads every module of the package folders under ``root`` with :mod:`ast` (no
code runs) and returns one line per import that the design card's "may import" table forbids.
``twice_loaded(modules, root)`` returns the files that ``sys.modules`` holds under two names: with the
folders at the repository root, ``python -m pytest`` puts the root on ``sys.path``, so ``import sim``
would load a second copy of ``minidiarc.sim`` beside the first and break every ``type(x) is ...``.
"""

from __future__ import annotations

import ast
from pathlib import Path

#: the package folders at the root and the dotted names they import as
FOLDERS = {
    "agent": "minidiarc.agent",
    "app": "minidiarc.app",
    "components": "minidiarc.components",
    "grammars": "minidiarc.grammars",
    "scripts_db": "minidiarc.scripts_db",
    "sim": "minidiarc.sim",
    "bench": "minidiarc.bench",
}

#: third-party libraries that only one place may import: library -> the module (or package) allowed
CONFINED = {
    "zenoh": "minidiarc.agent.bus",
    "pybullet": "minidiarc.sim",
    "pybullet_data": "minidiarc.sim",
    "pybullet_utils": "minidiarc.sim",
    "unified_planning": "minidiarc.agent.planning",
    "up_pyperplan": "minidiarc.agent.planning",
    "PIL": "minidiarc.app.picture",
}


def module_name(root: Path, path: Path) -> str:
    rel = path.relative_to(root)
    dotted = [FOLDERS[rel.parts[0]], *rel.parts[1:]]
    dotted[-1] = dotted[-1].removesuffix(".py")
    if dotted[-1] == "__init__":
        dotted.pop()
    return ".".join(dotted)


def imports_of(path: Path, name: str) -> list[tuple[int, str]]:
    """Every module ``path`` (imported as ``name``) imports, absolute, with its line."""
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found: list[tuple[int, str]] = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found += [(node.lineno, alias.name) for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[: len(base) - node.level + 1]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            found.append((node.lineno, target))
            # ``from minidiarc.components import nl`` imports the submodule too
            found += [(node.lineno, f"{target}.{alias.name}") for alias in node.names]
    return found


def _layer(name: str) -> str:
    """The row of DESIGN.md's table a module belongs to."""
    for layer in ("agent", "app", "components", "sim", "bench"):
        if name == f"minidiarc.{layer}" or name.startswith(f"minidiarc.{layer}."):
            return layer
    return "data"


def _component(name: str) -> str:
    return ".".join(name.split(".")[:3])  # minidiarc.components.<name>


def _inside(name: str, owner: str) -> bool:
    return name == owner or name.startswith(owner + ".")


def import_violations(root: Path) -> list[str]:
    problems: list[str] = []
    for folder in FOLDERS:
        for path in sorted((root / folder).rglob("*.py")):
            name = module_name(root, path)
            layer = _layer(name)
            for line, target in imports_of(path, name):
                where = f"{path.relative_to(root)}:{line}"
                top = target.split(".")[0]
                if top in CONFINED and not _inside(name, CONFINED[top]):
                    problems.append(f"{where}: {top} may be imported only by {CONFINED[top]}")
                if not target.startswith("minidiarc."):
                    continue
                if top in FOLDERS:
                    problems.append(f"{where}: imports {target} by its folder name, not minidiarc.{target}")
                other = _layer(target)
                if layer == "agent" and other in ("components", "sim", "app", "bench"):
                    problems.append(f"{where}: the kernel imports {target}")
                elif layer == "components":
                    if other in ("sim", "app", "bench"):
                        problems.append(f"{where}: a component imports {target}")
                    elif other == "components" and _component(target) not in (_component(name), "minidiarc.components"):
                        problems.append(f"{where}: {_component(name)} imports another component, {target}")
                elif layer == "sim" and other in ("components", "app", "bench"):
                    problems.append(f"{where}: the simulator imports {target}")
    return problems


def twice_loaded(modules: dict, root: Path) -> dict[str, list[str]]:
    """Files of the package folders that ``modules`` (``sys.modules``) holds under more than one name."""
    names: dict[str, list[str]] = {}
    root = root.resolve()
    for name, module in list(modules.items()):
        file = getattr(module, "__file__", None)
        if not file:
            continue
        path = Path(file).resolve()
        if path.is_relative_to(root) and path.relative_to(root).parts[0] in FOLDERS:
            names.setdefault(str(path), []).append(name)
    return {file: sorted(n) for file, n in names.items() if len(n) > 1 or not n[0].startswith("minidiarc.")}



def _modules(root: Path, folders) -> dict[str, Path]:
    return {module_name(root, path): path for folder in folders for path in sorted((root / folder).rglob("*.py"))}


def import_graph(root: Path, folders=tuple(FOLDERS)) -> dict[str, dict[str, int]]:
    """Module -> {module it imports: the line}, over the package modules of ``folders``.

    Every import counts, at the top of a file or inside a function or an ``if TYPE_CHECKING:``: an import
    moved into a function to dodge a circle is still a circle. ``from package import module`` is an edge
    to the module only, and a module's own package is no edge: a package's ``__init__`` that re-exports
    its modules makes no circle with them."""
    modules = _modules(root, folders)
    graph: dict[str, dict[str, int]] = {}
    for name, path in modules.items():
        found = imports_of(path, name)
        submodules = {t for _, t in found if t in modules}
        edges: dict[str, int] = {}
        for line, target in found:
            if any(t.rpartition(".")[0] == target for t in submodules):
                continue                                # the package of ``from package import module``
            while target and target not in modules:     # ``from module import name``
                target = target.rpartition(".")[0]
            if target and target != name:
                edges.setdefault(target, line)
        graph[name] = edges
    return graph


def import_cycles(root: Path, folders=tuple(FOLDERS)) -> list[str]:
    """One line per import circle found among the modules of ``folders`` (at least one for each circle
    there is): ``a -> b (a.py:3) -> a (b.py:7)``, each arrow with the file and line of its import."""
    graph, files = import_graph(root, folders), _modules(root, folders)
    cycles: list[str] = []
    done: set[str] = set()
    path: list[str] = []

    def visit(node: str) -> None:     # depth first: an import of a module on the current path closes a circle
        path.append(node)
        for nxt in sorted(graph[node]):
            if nxt in path:
                loop = path[path.index(nxt):] + [nxt]
                cycles.append(" -> ".join([loop[0]] + [
                    f"{b} ({files[a].relative_to(root)}:{graph[a][b]})" for a, b in zip(loop, loop[1:])]))
            elif nxt not in done and nxt in graph:
                visit(nxt)
        path.pop()
        done.add(node)

    for node in sorted(graph):
        if node not in done:
            visit(node)
    return cycles
