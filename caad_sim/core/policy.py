"""The Policy protocol and what a policy returns (Plan or Control)."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any, Protocol, runtime_checkable

import numpy as np

from caad_sim.core.observation import Observation
from caad_sim.core.types import MapData, Route, Scene
from caad_sim.geometry.polyline import Polyline, resample_polyline

TEMPORAL_STEPS = 6  # waypoints every 0.5 s for 3 s
TEMPORAL_DT = 0.5
TRAJECTORY_STEPS = 8  # a 4 s trajectory at 0.5 s (NAVSIM's), a Plan's optional `trajectory`
PLAN_DETAILS = ("trajectory", "modes", "mode_scores", "selected_mode", "agent_futures", "agent_ids")
SPATIAL_STEP = 2.0  # m between spatial points
SPATIAL_POINTS = 10


@dataclass(frozen=True)
class Plan:
    """Ego-frame plan as HiP-AD and CaAD output it."""

    temporal: np.ndarray  # (6, 2) positions at 0.5 s, 1.0 s, ... 3.0 s
    spatial: np.ndarray  # (K, 2) points every 2 m along the path
    extras: Mapping[str, Any] = field(default_factory=dict)  # anything else the policy reports; caad-sim reads none of it
    # What else a planner may report, each read by a named part of caad-sim:
    trajectory: np.ndarray | None = None  # (8, 2) the 4 s the temporal plan is the first 3 s of (`caad-sim pdms` scores it)
    modes: np.ndarray | None = None  # (M, T, 2), T >= 6 at 0.5 s: every planning mode (drawn by --rerun)
    mode_scores: np.ndarray | None = None  # (M,) the modes' scores
    selected_mode: int | None = None  # the mode the plan follows (its 4 s are the trajectory pdms scores, absent one)
    agent_futures: np.ndarray | None = None  # (A, T, 2) the agents' predicted futures (drawn by --rerun)
    agent_ids: np.ndarray | None = None  # (A,) their labels

    def __post_init__(self):
        # These keys in `extras` (a policy written before the fields, or a Plan off the policy
        # process's pipe) fill their fields.
        moved = {k: self.extras[k] for k in PLAN_DETAILS if k in self.extras}
        if moved:
            for k, v in moved.items():
                if getattr(self, k) is None:
                    object.__setattr__(self, k, int(v) if k == "selected_mode" else v)
            object.__setattr__(self, "extras", {k: v for k, v in self.extras.items() if k not in moved})

    def details(self) -> dict[str, Any]:
        """The optional fields that are set, by name (with `extras`: what crosses the policy process's pipe)."""
        return {k: getattr(self, k) for k in PLAN_DETAILS if getattr(self, k) is not None}

    def is_finite(self) -> bool:
        return bool(np.all(np.isfinite(self.temporal)) and np.all(np.isfinite(self.spatial)))

    @staticmethod
    def along_path(path: np.ndarray, distance_at: np.ndarray, extras=None) -> Plan:
        """A plan on an ego-frame path (starting at the ego) with the distance travelled at each
        0.5 s waypoint time; distances past the temporal plan's 3 s make its `trajectory`."""
        poly = Polyline(path) if len(path) >= 2 else Polyline(np.array([[0.0, 0.0], [1e-3, 0.0]]))
        points, _ = poly.interpolate(np.asarray(distance_at, dtype=float))
        return Plan(temporal=points[:TEMPORAL_STEPS], spatial=spatial_points(poly), extras=dict(extras or {}),
                    trajectory=points if len(points) > TEMPORAL_STEPS else None)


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

    scene: Scene
    map: MapData
    route: Route


@runtime_checkable
class Policy(Protocol):
    name: str
    privileged: bool  # True: act() also receives a WorldView
    # Optional `uses_observation = False`: act() gets obs=None, for a privileged policy that plans
    # from the WorldView alone (building the Observation is a third of the harness step).
    # Optional `observation_version`: the Observation act() gets (core/observation.py LAYOUT);
    # the newest when it is not set. A policy trained on layout 1 asks for "caad-obs-2".

    def reset(self, episode: EpisodeInfo) -> None: ...

    def act(self, obs: Observation | None, world: WorldView | None) -> Plan | Control: ...
