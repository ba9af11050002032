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
    if name.startswith("minidiarc.agent.app"):
        return "app"
    for layer in ("agent", "components", "sim", "bench"):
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
