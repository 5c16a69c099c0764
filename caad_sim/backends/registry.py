"""The engines caad-sim runs on, by name: how to build one and which scenario types it plays. The
runner, the CLI's `--backend` choices, `caad-sim list scenarios`, the gym environment, collection
and PDMS all read this table, so a new engine is its package and one entry here."""

from __future__ import annotations

import importlib
from dataclasses import dataclass

from caad_sim.core.errors import SpecError

# Scenario types on highways and straight or curved roads, with no junction, light, pedestrian or
# emergency vehicle: what a kinematic IDM/MOBIL traffic model can play faithfully.
HIGHWAY_TYPES = (
    "Accident", "ConstructionObstacle", "ControlLoss", "HardBreakRoute", "HazardAtSideLane", "HighwayCutIn",
    "HighwayExit", "MergerIntoSlowTraffic", "MergerIntoSlowTrafficV2", "ParkedObstacle", "ParkingCutIn",
    "SequentialLaneChange", "StaticCutIn",
)


@dataclass(frozen=True)
class Engine:
    name: str
    backend: str  # module:class of its Backend, imported only when one is made (an engine's import is heavy)
    summary: str  # for --backend's help
    plays: tuple[str, ...] | None = None  # the scenario types it plays; None: every one
    why_not: str = ""  # what a route of another type is told
    one_per_process: bool = False  # libsumo holds one simulation per process

    def refusal(self, scenario_type: str) -> str | None:
        """Why this engine does not play the type, or None when it does."""
        return None if self.plays is None or scenario_type in self.plays else self.why_not

    def make(self):
        module, cls = self.backend.split(":")
        return getattr(importlib.import_module(module), cls)()

    def check(self) -> None:
        """What must hold in the main process before any route: both engines lay their roads out
        with netconvert into the network cache, which must be writable."""
        from caad_sim.backends.sumo.netgen import check_cache_dir

        check_cache_dir()


ENGINES = {e.name: e for e in (
    Engine("sumo", "caad_sim.backends.sumo:SumoBackend", "every type", one_per_process=True),
    Engine("highway", "caad_sim.backends.highway:HighwayBackend", "highway-env; the highway and road types",
           HIGHWAY_TYPES, "highway-env has no traffic lights, stop signs, junction right of way, pedestrians or "
           "opposite-lane overtaking; run it with --backend sumo"),
)}
DEFAULT_ENGINE = "sumo"


def engine(name: str) -> Engine:
    if name not in ENGINES:
        raise SpecError("--backend", "backend", f"one of {', '.join(ENGINES)}", name)
    return ENGINES[name]


def make_backend(name: str):
    return engine(name).make()


def engines_playing(scenario_type: str) -> list[str]:
    return [name for name, e in ENGINES.items() if e.refusal(scenario_type) is None]
