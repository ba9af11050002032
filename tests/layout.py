"""The layout rules of docs/architecture.md "Layout" as functions a test can run (and break on purpose).

``import_violations(root)`` reads every module of the package folders under ``root`` with :mod:`ast` (no
code runs) and returns one line per import that the "may import" table forbids.
``twice_loaded(modules, root)`` returns the files that ``sys.modules`` holds under two names: with the
folders at the repository root, ``python -m pytest`` puts the root on ``sys.path``, so ``import sim``
would load a second copy of ``minidiarc.sim`` beside the first and break every ``type(x) is ...``.
"""

from __future__ import annotations

import ast
import re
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
    """The row of the layout table a module belongs to."""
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
                if top in FOLDERS:
                    problems.append(f"{where}: imports {target} by its folder name, not minidiarc.{target}")
                if not target.startswith("minidiarc."):
                    continue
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


YAML_READERS = frozenset({"load", "safe_load", "full_load", "unsafe_load", "load_all", "safe_load_all",
                          "compose", "compose_all", "parse"})
"""PyYAML's readers: only :mod:`minidiarc.agent.yamlsafe` calls them (plain YAML, YAML 1.2 booleans)."""

YAML_MODULE = "minidiarc.agent.yamlsafe"


def yaml_reads(root: Path) -> list[str]:
    """One line per call of a PyYAML reader (``yaml.safe_load(...)``, ``yaml.load(...)``, ...) outside the
    kernel's one YAML reader."""
    found: list[str] = []
    for folder in FOLDERS:
        for path in sorted((root / folder).rglob("*.py")):
            if module_name(root, path) == YAML_MODULE:
                continue
            tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
            for node in ast.walk(tree):
                if (isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute)
                        and isinstance(node.func.value, ast.Name) and node.func.value.id == "yaml"
                        and node.func.attr in YAML_READERS):
                    found.append(f"{path.relative_to(root)}:{node.lineno}: yaml.{node.func.attr} "
                                 f"(read YAML with {YAML_MODULE})")
    return found


_CITED = re.compile(r'docs/([A-Za-z0-9_-]+\.md)(?:\s+"([^"\n]+)")?')
_OUTSIDE = re.compile(r"DESIGN\.md|design card|/w[o]rk/|/h[o]me/[A-Za-z]|/Users/[A-Za-z]|[A-Z]:\\\\Users")
"""A document outside the repository, or a path on someone's machine."""


def _cited_files(root: Path) -> list[Path]:
    own = {root / "tests" / "layout.py", root / "tests" / "test_layout.py"}       # the check and its cases
    files = [p for folder in [*FOLDERS, "tests"] for p in sorted((root / folder).rglob("*"))
             if p.suffix in (".py", ".yaml", ".lark", ".toml") and "corpus" not in p.parts and p.is_file()
             and p not in own]
    return files + sorted((root / "docs").glob("*.md")) + [root / "pyproject.toml"]


def doc_citations(root: Path) -> list[str]:
    """One line per citation that leads nowhere: a page of ``docs/`` or a section of it that does not
    exist, a document outside the repository (``DESIGN.md``), a path on a developer's machine."""
    problems: list[str] = []
    for path in _cited_files(root):
        text = path.read_text(encoding="utf-8")
        where = path.relative_to(root)
        for m in _OUTSIDE.finditer(text):
            line = text.count("\n", 0, m.start()) + 1
            problems.append(f"{where}:{line}: cites {m.group()!r}, outside the repository")
        for m in _CITED.finditer(text):
            line = text.count("\n", 0, m.start()) + 1
            page = root / "docs" / m.group(1)
            if not page.is_file():
                problems.append(f"{where}:{line}: cites docs/{m.group(1)}, which does not exist")
            elif m.group(2) and not re.search(rf"^#+ {re.escape(m.group(2))}\s*$", page.read_text(encoding="utf-8"), re.M):
                problems.append(f"{where}:{line}: cites docs/{m.group(1)} \"{m.group(2)}\", which has no such section")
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
