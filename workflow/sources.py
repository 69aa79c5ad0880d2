"""Which repository files a step's code imports, for the rules' ``code`` inputs: editing a
module reruns exactly the steps whose code imports it (at any depth, imports inside functions
included), and nothing else."""

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
#: the swimgeom.* subpackages, as pyproject.toml's package-dir maps them (tested)
PACKAGES = ("cli", "derivation", "files", "figures", "fmu", "hydrodynamics", "model", "workflow")


def _file(module: str) -> Path | None:
    parts = module.split(".")
    if parts[0] != "swimgeom" or len(parts) < 2 or parts[1] not in PACKAGES:
        return None
    base = ROOT.joinpath(*parts[1:])
    for candidate in (base.with_suffix(".py"), base / "__init__.py"):
        if candidate.is_file():
            return candidate
    return None


def _imports(path: Path, module: str) -> set[str]:
    package = module if path.name == "__init__.py" else module.rsplit(".", 1)[0]
    found = set()
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            found.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.rsplit(".", node.level - 1)[0] if node.level > 1 else package
                base = f"{base}.{node.module}" if node.module else base
            else:
                base = node.module or ""
            found.add(base)
            found.update(f"{base}.{alias.name}" for alias in node.names)  # submodules
    return found


def closure(*modules: str) -> list[str]:
    """Repo-relative paths of ``modules`` and of every swimgeom module they import."""
    seen: dict[str, Path] = {}
    todo = list(modules)
    while todo:
        module = todo.pop()
        path = _file(module)
        if path is None or module in seen:
            continue
        seen[module] = path
        parent = module.rsplit(".", 1)[0]
        if parent != module and parent.count(".") >= 1:
            todo.append(parent)  # importing a.b.c runs a/b/__init__.py
        todo.extend(_imports(path, module))
    return sorted({str(p.relative_to(ROOT)) for p in seen.values()})
