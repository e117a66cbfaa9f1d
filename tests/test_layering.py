"""The package's layers, and the rule that no import runs upward (docs/architecture.md).

Each layer may import the layers below it and its own modules, never a layer above
it nor a shell beside it: fast time and the service are two shells around one
decision, and neither knows the other.
"""

from __future__ import annotations

import ast
import importlib
import pkgutil

import fisra_sitl
import pytest

import fisra_companion

# Lowest first. The package top (its version and its errors) is below everything.
LAYERS = {
    "fisra_companion": -1,
    "fisra_companion.errors": -1,
    "fisra_companion.core": 0,
    "fisra_companion.formats": 1,
    "fisra_companion.fis": 2,
    "fisra_companion.decision": 3,
    "fisra_companion.fasttime": 4,
    "fisra_companion.service": 4,
    "fisra_companion.studies": 5,
    "fisra_sitl": 5,
    "fisra_companion.cli": 6,
    "fisra_sitl.cli": 7,  # built on the CLI helpers of fisra_companion.cli.common
}


def layer_of(module: str) -> str | None:
    """The longest LAYERS name that is ``module`` or a package holding it."""
    parts = module.split(".")
    for n in range(len(parts), 0, -1):
        name = ".".join(parts[:n])
        if name in LAYERS:
            return name
    return None


def imported(source: str, module: str, is_package: bool) -> set[str]:
    """Every module named by an import anywhere in ``source`` (functions included)."""
    package = module if is_package else module.rpartition(".")[0]
    names: set[str] = set()
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            names |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                up = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join([*up, base] if base else up)
            names.add(base)
            names |= {f"{base}.{a.name}" for a in node.names}  # `from pkg import module`
    return names


def violations(source: str, module: str, is_package: bool = False) -> list[str]:
    """The imports of ``module`` that run upward or sideways, as readable lines."""
    own = layer_of(module)
    out = []
    for name in sorted(imported(source, module, is_package)):
        target = layer_of(name)
        if target is None or target == own or LAYERS[target] < 0:
            continue
        if LAYERS[target] >= LAYERS[own] and not name.startswith(own + "."):
            out.append(f"{module} (layer {own}) imports {name} (layer {target})")
    return out


def all_modules() -> list[tuple[str, bool]]:
    found = [("fisra_companion", True), ("fisra_sitl", True)]
    for pkg in (fisra_companion, fisra_sitl):
        for info in pkgutil.walk_packages(pkg.__path__, pkg.__name__ + "."):
            found.append((info.name, info.ispkg))
    return found


MODULES = all_modules()


@pytest.mark.parametrize(("module", "is_package"), MODULES, ids=[m for m, _ in MODULES])
def test_no_import_runs_upward(module, is_package):
    mod = importlib.import_module(module)
    assert layer_of(module) is not None, f"{module}: in no layer of LAYERS"
    with open(mod.__file__, encoding="utf-8") as f:
        assert violations(f.read(), module, is_package) == []


def test_the_check_catches_an_upward_import():
    """The rule can fail: a core module that imports the CLI, a fast-time module that
    imports the service, and a relative import out of the decision into studies."""
    assert violations("from fisra_companion.cli.common import Parser", "fisra_companion.core.x")
    assert violations("import fisra_companion.service.app", "fisra_companion.fasttime.evaluate")
    assert violations(
        "def f():\n    from ..studies import report", "fisra_companion.decision.threats"
    )
    assert not violations("from fisra_companion.core import dynamics", "fisra_companion.fis.io")
    assert not violations("from . import threats", "fisra_companion.decision.avoidance")


def test_the_package_top_holds_at_most_three_modules():
    top = [i.name for i in pkgutil.iter_modules(fisra_companion.__path__) if not i.ispkg]
    assert len(top) + 1 <= 3, top  # + __init__
