"""The Policy protocol and what a policy returns (Plan or Control)."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any, Protocol, runtime_checkable

import numpy as np

from caad_sim.geometry.polyline import Polyline, resample_polyline

TEMPORAL_STEPS = 6  # waypoints every 0.5 s for 3 s
TEMPORAL_DT = 0.5
SPATIAL_STEP = 2.0  # m between spatial points
SPATIAL_POINTS = 10


@dataclass(frozen=True)
class Plan:
    """Ego-frame plan as HiP-AD and CaAD output it."""

    temporal: np.ndarray  # (6, 2) positions at 0.5 s, 1.0 s, ... 3.0 s
    spatial: np.ndarray  # (K, 2) points every 2 m along the path
    # Optional, for visualisation: "modes" (M, T, 2) with T >= 6 at 0.5 s, "mode_scores" (M,), "agent_futures" (A, T, 2) ...
    extras: Mapping[str, Any] = field(default_factory=dict)

    def is_finite(self) -> bool:
        return bool(np.all(np.isfinite(self.temporal)) and np.all(np.isfinite(self.spatial)))

    @staticmethod
    def along_path(path: np.ndarray, distance_at: np.ndarray, extras=None) -> Plan:
        """A plan on an ego-frame path (starting at the ego) with the distance travelled at each
        temporal waypoint time."""
        poly = Polyline(path) if len(path) >= 2 else Polyline(np.array([[0.0, 0.0], [1e-3, 0.0]]))
        temporal, _ = poly.interpolate(np.asarray(distance_at, dtype=float))
        return Plan(temporal=temporal, spatial=spatial_points(poly), extras=extras or {})


def spatial_points(path: Polyline) -> np.ndarray:
    """(SPATIAL_POINTS, 2): every SPATIAL_STEP m along an ego-frame path that starts at the ego;
    a path too short is continued along its last heading."""
    spatial = resample_polyline(path.points, SPATIAL_STEP)[1 : SPATIAL_POINTS + 1]
    if len(spatial) < SPATIAL_POINTS:
        last, heading = path.interpolate(path.length)
        ext = np.arange(1, SPATIAL_POINTS - len(spatial) + 1)[:, None] * SPATIAL_STEP
        start = spatial[-1] if len(spatial) else last
        spatial = np.vstack([spatial, start + ext * np.array([np.cos(heading), np.sin(heading)])])
    return spatial


@dataclass(frozen=True)
class Control:
    """A direct control; `plan` is optional and only drawn."""

    accel: float  # m/s^2
    steer: float  # road-wheel angle, rad, positive left
    plan: Plan | None = None

    def is_finite(self) -> bool:
        return bool(np.isfinite(self.accel) and np.isfinite(self.steer))


@dataclass(frozen=True)
class EpisodeInfo:
    route_id: str
    scenario_type: str
    seed: int


@dataclass(frozen=True)
class WorldView:
    """What only a privileged policy may read: the present Scene, the MapData and the Route."""

    scene: Any
    map: Any
    route: Any


@runtime_checkable
class Policy(Protocol):
    name: str
    privileged: bool  # True: act() also receives a WorldView
    # Optional `uses_observation = False`: act() gets obs=None, for a privileged policy that plans
    # from the WorldView alone (building the Observation is a third of the harness step).

    def reset(self, episode: EpisodeInfo) -> None: ...

    def act(self, obs, world: WorldView | None) -> Plan | Control: ...
