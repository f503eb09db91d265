"""Imports run one way, downwards: the faces reach into no other module's private names, the
golden tests and the command line do not import each other, and the limit validator takes
plain data, below the session."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "almove"
FACES = ["cli.py", "repl.py", "golden.py", "runner.py",
         *sorted(f"output/{p.name}" for p in (PACKAGE / "output").glob("*.py"))]


def _tree(name: str) -> ast.Module:
    return ast.parse((PACKAGE / name).read_text(encoding="utf-8"), filename=name)


def _imported(name: str) -> set[str]:
    """The modules ``name`` imports, as absolute names (relative imports resolved)."""
    package = ["almove", *Path(name).parent.parts]
    found: set[str] = set()
    for node in ast.walk(_tree(name)):
        if isinstance(node, ast.Import):
            found |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            base = package[:len(package) - node.level + 1] if node.level else []
            module = ".".join(base + ([node.module] if node.module else []))
            found.add(module)
            found |= {f"{module}.{a.name}" for a in node.names}
    return found


@pytest.mark.parametrize("name", FACES)
def test_a_face_reaches_into_no_private_name(name):
    reaches = []
    for node in ast.walk(_tree(name)):
        if isinstance(node, ast.Attribute) and node.attr.startswith("_") and not node.attr.startswith("__"):
            if not (isinstance(node.value, ast.Name) and node.value.id == "self"):
                reaches.append(f"{name}:{node.lineno}: {ast.unparse(node)}")
        if isinstance(node, ast.ImportFrom):
            reaches += [f"{name}:{node.lineno}: import {a.name}" for a in node.names
                        if a.name.startswith("_") and not a.name.startswith("__")]
    assert reaches == []


@pytest.mark.parametrize("name", ["golden.py", "runner.py"])
def test_the_golden_tests_and_the_runner_do_not_import_the_command_line(name):
    assert "almove.cli" not in _imported(name)


def test_the_validator_imports_neither_the_session_nor_a_face():
    imported = _imported("execution/validate.py")
    assert not {m for m in imported if m.startswith(("almove.interp", "almove.cli", "almove.repl"))}


#: The layers, top down (docs/commands.md, "Layout"): a package may import its own layer's
#: modules and any layer below it. The one exception: planning plans within the limits that
#: execution checks, through execution/limits.py, a leaf that imports only the errors.
LAYERS = [
    {"cli", "repl", "golden", "runner", "__main__"},
    {"output"},
    {"interp"},
    {"lang"},
    {"execution"},
    {"planning"},
    {"kinematics"},
    {"values"},
    {"errors", "__version__"},
]
ALLOWED_UPWARD = {("planning", "almove.execution.limits")}


def _layer(package: str) -> int:
    return next(i for i, layer in enumerate(LAYERS) if package in layer)


@pytest.mark.parametrize("name", sorted(str(p.relative_to(PACKAGE)) for p in PACKAGE.rglob("*.py")
                                        if p.parent != PACKAGE or p.name not in ("__init__.py",)))
def test_imports_run_downwards(name):
    own = Path(name).parts[0].removesuffix(".py")
    upward = []
    for module in _imported(name):
        parts = module.split(".")
        if parts[0] != "almove" or len(parts) < 2:
            continue
        target = parts[1]
        if target in {"errors", "__version__"} or _layer(target) >= _layer(own):
            continue
        if not any(own == a and (module == m or module.startswith(m + ".")) for a, m in ALLOWED_UPWARD):
            upward.append(module)
    assert not upward, f"{name} imports a layer above it: {upward}"
