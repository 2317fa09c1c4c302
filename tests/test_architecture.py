"""The architecture's rules that the import linter cannot see (docs/architecture.md).

``make lint`` checks the layers and the absence of cycles (import-linter, see
``.importlinter``), unused names and arguments (ruff, vulture). These tests
check the rest on the source itself:

- no function-local import of a rigkit module (a cycle or a layering breach
  hidden from the linter), unless the line says why it is deferred;
- no private name (``_x``) imported from another module;
- every public function and class of ``rigkit.core`` and ``rigkit.io`` has an
  Examples section, which ``--doctest-modules`` runs.
"""

from __future__ import annotations

import ast
import importlib
import inspect
import pkgutil
from pathlib import Path

import pytest

import rigkit

SRC = Path(rigkit.__file__).parent
MODULES = sorted(p for p in SRC.rglob("*.py") if "static" not in p.parts)


def _tree(path: Path) -> ast.Module:
    return ast.parse(path.read_text(), filename=str(path))


def _rigkit_module(node: ast.AST, path: Path) -> str | None:
    """The rigkit module an import node imports from, or None."""
    if isinstance(node, ast.ImportFrom):
        if node.level:  # relative import: resolve against the file's package
            pkg = path.relative_to(SRC.parent).with_suffix("").parts[: -node.level]
            return ".".join(pkg + ((node.module,) if node.module else ()))
        mod = node.module or ""
    elif isinstance(node, ast.Import):
        mod = next((a.name for a in node.names if a.name.split(".")[0] == "rigkit"), "")
    else:
        return None
    return mod if mod.split(".")[0] == "rigkit" else None


def test_no_function_local_imports_of_rigkit_modules():
    found = []
    for path in MODULES:
        lines = path.read_text().splitlines()
        for fn in ast.walk(_tree(path)):
            if not isinstance(fn, (ast.FunctionDef, ast.AsyncFunctionDef)):
                continue
            for node in ast.walk(fn):
                mod = _rigkit_module(node, path)
                if mod and "deferred" not in lines[node.lineno - 1]:
                    found.append(f"{path.relative_to(SRC)}:{node.lineno} imports {mod} inside {fn.name}()")
    assert not found, "function-local imports of rigkit modules:\n" + "\n".join(found)


def test_no_private_names_imported_across_modules():
    found = []
    for path in MODULES:
        for node in ast.walk(_tree(path)):
            if isinstance(node, ast.ImportFrom) and _rigkit_module(node, path):
                for alias in node.names:
                    if alias.name.startswith("_") and not alias.name.startswith("__"):
                        found.append(f"{path.relative_to(SRC)}:{node.lineno} imports {alias.name} from {node.module}")
            if isinstance(node, ast.ImportFrom) and _rigkit_module(node, path) and node.module:
                if any(part.startswith("_") and not part.startswith("__") for part in node.module.split(".")):
                    found.append(f"{path.relative_to(SRC)}:{node.lineno} imports the private module {node.module}")
    assert not found, "private names imported across modules:\n" + "\n".join(found)


def _public_api(package: str):
    pkg = importlib.import_module(package)
    for info in pkgutil.iter_modules(pkg.__path__, package + "."):
        if info.name.rsplit(".", 1)[-1].startswith("_"):
            continue
        mod = importlib.import_module(info.name)
        for name, obj in vars(mod).items():
            if name.startswith("_") or getattr(obj, "__module__", None) != mod.__name__:
                continue
            if inspect.isfunction(obj) or inspect.isclass(obj):
                yield f"{mod.__name__}.{name}", obj


@pytest.mark.parametrize("package", ["rigkit.core", "rigkit.io"])
def test_core_and_io_public_functions_have_examples(package):
    missing = [name for name, obj in _public_api(package)
               if ">>>" not in (inspect.getdoc(obj) or "") or "Examples" not in (inspect.getdoc(obj) or "")]
    assert not missing, f"public {package} functions and classes without a doctest Example:\n" + "\n".join(missing)
