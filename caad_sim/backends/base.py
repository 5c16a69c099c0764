"""What the episode loop calls on an engine. Under it, the actors and the Scene read-out speak the
TraCI subset of core/engine.py."""

from __future__ import annotations

from typing import Protocol

from caad_sim.core.types import EgoState, MapData, Route, Scene
from caad_sim.scenario.builder import Scenario


class Backend(Protocol):
    name: str

    def reset(self, scenario: Scenario, seed: int, ego_size: tuple[float, float] = ...) -> tuple[MapData, Route, Scene]:
        """Build the route's world from the scenario built for it and start the traffic; ego_size is
        the ego's (length, width), m."""

    def step(self, ego: EgoState) -> Scene:
        """Place the ego where the bicycle model put it, advance the traffic 0.1 s, read the Scene."""

    def close(self) -> None: ...
