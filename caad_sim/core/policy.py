"""The Policy protocol and what a policy returns (Plan or Control)."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any, Protocol, runtime_checkable

import numpy as np

from caad_sim.geometry.polyline import Polyline, resample_polyline

TEMPORAL_STEPS = 6  # waypoints every 0.5 s for 3 s
TEMPORAL_DT = 0.5
TRAJECTORY_STEPS = 8  # a 4 s trajectory at 0.5 s (NAVSIM's), the optional extra "trajectory" of a Plan
SPATIAL_STEP = 2.0  # m between spatial points
SPATIAL_POINTS = 10


@dataclass(frozen=True)
class Plan:
    """Ego-frame plan as HiP-AD and CaAD output it."""

    temporal: np.ndarray  # (6, 2) positions at 0.5 s, 1.0 s, ... 3.0 s
    spatial: np.ndarray  # (K, 2) points every 2 m along the path
    # Optional: "trajectory" (8, 2), the 4 s the temporal plan is the first 3 s of (`caad-sim pdms` scores it);
    # for visualisation "modes" (M, T, 2) with T >= 6 at 0.5 s, "mode_scores" (M,), "agent_futures" (A, T, 2) ...
    extras: Mapping[str, Any] = field(default_factory=dict)

    def is_finite(self) -> bool:
        return bool(np.all(np.isfinite(self.temporal)) and np.all(np.isfinite(self.spatial)))

    @staticmethod
    def along_path(path: np.ndarray, distance_at: np.ndarray, extras=None) -> Plan:
        """A plan on an ego-frame path (starting at the ego) with the distance travelled at each
        0.5 s waypoint time; distances past the temporal plan's 3 s make its "trajectory" extra."""
        poly = Polyline(path) if len(path) >= 2 else Polyline(np.array([[0.0, 0.0], [1e-3, 0.0]]))
        points, _ = poly.interpolate(np.asarray(distance_at, dtype=float))
        extras = dict(extras or {})
        if len(points) > TEMPORAL_STEPS:
            extras["trajectory"] = points
        return Plan(temporal=points[:TEMPORAL_STEPS], spatial=spatial_points(poly), extras=extras)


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
