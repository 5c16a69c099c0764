"""The Backend protocol."""

from __future__ import annotations

from typing import Protocol

from caad_sim.scenario.spec import RouteEntry
from caad_sim.world.types import EgoState, MapData, Route, Scene


class EngineError(RuntimeError):
    """The simulator failed; the route ends as 'Failed - Simulation crashed'."""


class Backend(Protocol):
    name: str

    def reset(self, entry: RouteEntry, seed: int) -> tuple[MapData, Route, Scene]: ...

    def step(self, ego: EgoState) -> Scene: ...

    def close(self) -> None: ...
