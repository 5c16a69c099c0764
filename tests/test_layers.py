"""The import contract (docs/architecture.md, "Layers"): a part of caad_sim imports only parts of
lower layers, or itself; never a part of its own layer, never one above. Imports inside functions
count as well: a lazy import may save start-up time, not hide an upward dependency."""

from __future__ import annotations

import ast
from pathlib import Path

import caad_sim

PACKAGE = Path(caad_sim.__file__).parent

# lowest first; a part is a subpackage of caad_sim or one of its top-level modules
LAYERS = [
    {"caad_sim"},  # the package root: the constants every stage shares
    {"geometry", "logs", "paths"},
    {"core"},  # the contracts: MapData, Route, Scene, Observation, Plan, Control, Policy, SpecError
    {"atomic"},  # the files every stage writes (it raises core's SpecError)
    {"scenario", "vehicle"},
    {"actors"},  # the scenario actors, on the engine contract (core/engine.py); both engines play them
    {"backends", "policies", "metrics"},
    {"model"},
    {"runner"},
    {"viz", "train"},
    {"envs"},  # the gymnasium environment renders with viz's frames
    {"cli", "api", "pytest_plugin"},
    {"__main__"},  # `python -m caad_sim`: the CLI
]
LAYER = {part: i for i, layer in enumerate(LAYERS) for part in layer}
# `caad_sim.run` and its siblings are the API's, loaded on first attribute access (PEP 562)
FACADE = {("caad_sim", "api")}


def part_of(path: Path) -> str:
    rel = path.relative_to(PACKAGE)
    return "caad_sim" if rel.parts == ("__init__.py",) else rel.parts[0].removesuffix(".py")


def imported_parts(tree: ast.AST) -> list[tuple[int, str]]:
    """(line, part) of every caad_sim import in the module, at any depth."""
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            names = [node.module]
            if node.module == "caad_sim":  # `from caad_sim import api, STEP_S`: a part, or the root's constants
                names = [f"caad_sim.{a.name}" if a.name in LAYER else "caad_sim" for a in node.names]
        else:
            continue
        for name in names:
            head = name.split(".")
            if head[0] == "caad_sim":
                out.append((node.lineno, head[1] if len(head) > 1 else "caad_sim"))
    return out


def violations(sources: dict[Path, str]) -> list[str]:
    found = []
    for path, text in sorted(sources.items()):
        src = part_of(path)
        for line, dst in imported_parts(ast.parse(text)):
            if dst == src or (src, dst) in FACADE:
                continue
            if dst not in LAYER or src not in LAYER:
                found.append(f"{path.relative_to(PACKAGE)}:{line}: {src} or {dst} is in no layer")
            elif LAYER[dst] >= LAYER[src]:
                where = "its own layer" if LAYER[dst] == LAYER[src] else "a higher layer"
                found.append(f"{path.relative_to(PACKAGE)}:{line}: {src} imports {dst}, of {where}")
    return found


def package_sources() -> dict[Path, str]:
    return {p: p.read_text() for p in PACKAGE.rglob("*.py")}


def test_every_part_of_the_package_has_a_layer():
    parts = {part_of(p) for p in PACKAGE.rglob("*.py")}
    assert parts <= set(LAYER), sorted(parts - set(LAYER))


def test_no_part_imports_its_own_layer_or_one_above():
    assert violations(package_sources()) == []


def test_an_upward_import_is_caught_even_inside_a_function():
    sources = package_sources()
    types = PACKAGE / "core" / "types.py"
    sources[types] += "\n\ndef _late():\n    from caad_sim.runner.executor import run_routes\n\n    return run_routes\n"
    scenario = PACKAGE / "scenario" / "spec.py"
    sources[scenario] += "\nfrom caad_sim.vehicle import bicycle  # a peer\n"
    found = violations(sources)
    assert any(f.startswith("core/types.py:") and "core imports runner, of a higher layer" in f for f in found), found
    assert any(f.startswith("scenario/spec.py:") and "its own layer" in f for f in found), found
    assert len(found) == 2, found


def test_a_planner_written_against_the_old_path_gets_the_same_contract():
    from caad_sim.core import policy
    from caad_sim.policies import base

    assert all(getattr(base, name) is getattr(policy, name) for name in base.__all__)
    assert {"Plan", "Control", "Policy", "WorldView", "EpisodeInfo"} <= set(base.__all__)
