"""The scorer's inputs and outputs: NAVSIM's constants, the ego trajectories, the agents' futures, the
ego's areas on the map and the result; the box corners every part uses."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from caad_sim.vehicle.bicycle import BicycleParams

if TYPE_CHECKING:  # an annotation only: the map module builds on this one
    from caad_sim.metrics.pdms.map import PDMMap

SCAN_WINDOW = 6  # steps scored per pass of the collision and TTC loops


@dataclass(frozen=True)
class PDMParams:
    """NAVSIM v1.1's scorer constants (default_scoring_parameters.yaml and the scorer's code)."""

    dt: float = 0.1
    stopped_speed: float = 5e-2  # m/s: collision typing, a stopped ego or track
    ttc_stopped_speed: float = 5e-3  # m/s: no TTC check below this ego speed
    ttc_steps: tuple[int, ...] = (0, 3, 6, 9)  # projection of the ego box at its speed, in steps
    ahead_deg: float = 30.0  # nuPlan's is_agent_ahead
    behind_deg: float = 150.0  # nuPlan's is_agent_behind
    progress_threshold: float = 5.0  # m: below it every proposal gets EP 1
    ddc_horizon_s: float = 1.0
    ddc_compliance: float = 2.0  # m of oncoming progress in the horizon
    ddc_violation: float = 6.0
    w_ep: float = 5.0
    w_ttc: float = 5.0
    w_comfort: float = 2.0
    w_ddc: float = 0.0  # v1.1: computed, weight 0
    static_collision: float = 0.5  # NC of an at-fault hit on a static object


@dataclass(frozen=True)
class EgoTrajectories:
    """B simulated ego trajectories, box centre poses at dt steps, t0 first. `accel_lon` and
    `accel_lat` feed the comfort terms (NAVSIM's bicycle model writes a lateral acceleration of 0)."""

    x: np.ndarray  # (B, T)
    y: np.ndarray
    yaw: np.ndarray
    speed: np.ndarray
    accel_lon: np.ndarray
    accel_lat: np.ndarray | None = None
    length: float = BicycleParams().length
    width: float = BicycleParams().width
    rear_to_centre: float = BicycleParams().rear_to_centre  # NAVSIM's reference point is the rear axle
    scene: np.ndarray | None = None  # (B,) int: which of the agents' scenes each trajectory lives in (None: one)

    @property
    def shape(self) -> tuple[int, int]:
        return self.x.shape

    def rear_axle(self) -> tuple[np.ndarray, np.ndarray]:
        return (self.x - self.rear_to_centre * np.cos(self.yaw), self.y - self.rear_to_centre * np.sin(self.yaw))


@dataclass(frozen=True)
class AgentFutures:
    """A agents over at least as many steps as the ego (v1.1 logs 1 s more, for TTC)."""

    x: np.ndarray  # (A, Ta)
    y: np.ndarray
    yaw: np.ndarray
    speed: np.ndarray
    length: np.ndarray  # (A,)
    width: np.ndarray
    is_agent: np.ndarray  # (A,) bool: vehicle, pedestrian or bicycle (NC 0); else a static object (NC 0.5)
    present: np.ndarray | None = None  # (A, Ta) bool: logged at that step (None: always); absent samples never hit
    scene: np.ndarray | None = None  # (A,) int: the scene an agent belongs to; it meets only that scene's trajectories

    def __len__(self) -> int:
        return len(self.length)

    @classmethod
    def empty(cls, steps: int) -> AgentFutures:
        z = np.zeros((0, steps))
        return cls(z, z, z, z, np.zeros(0), np.zeros(0), np.zeros(0, dtype=bool))


@dataclass(frozen=True)
class Areas:
    """Per (trajectory, step): nuPlan's ego-area flags and the rear axle. Whether the box straddles
    lanes is asked only where a collision or TTC hit needs it (`multiple_lanes_at`): the lanes'
    many boundaries make it the dearest question of all."""

    ego: EgoTrajectories = field(repr=False)
    pdm_map: PDMMap = field(repr=False)
    non_drivable: np.ndarray
    oncoming: np.ndarray
    in_intersection: np.ndarray
    rear_x: np.ndarray  # the rear axle, NAVSIM's reference point for ahead and behind
    rear_y: np.ndarray

    def multiple_lanes_at(self, b, t) -> np.ndarray:
        """The corners lie in more than one lane and no lane holds all four, at (b, t) pairs."""
        e, m = self.ego, self.pdm_map
        key, back = np.unique(np.asarray(b) * e.shape[1] + np.asarray(t), return_inverse=True)  # hits share steps
        ub, ut = key // e.shape[1], key % e.shape[1]
        cx, cy = _corners(e.x[ub, ut], e.y[ub, ut], e.yaw[ub, ut], e.length, e.width)
        lane = m.regions.masks(cx, cy, m.lane_bits) & m.lane_bits  # (N, 4, W)
        some = np.bitwise_or.reduce(lane, axis=-2)
        every = np.bitwise_and.reduce(lane, axis=-2)
        return ((np.bitwise_count(some).sum(axis=-1) > 1) & ~every.any(axis=-1))[back.ravel()].reshape(np.shape(b))

    @property
    def multiple_lanes(self) -> np.ndarray:
        """(B, T), for inspection."""
        B, T = self.ego.shape
        b, t = np.meshgrid(np.arange(B), np.arange(T), indexing="ij")
        return self.multiple_lanes_at(b.ravel(), t.ravel()).reshape(B, T)


@dataclass(frozen=True)
class PDMResult:
    nc: np.ndarray  # (B,)
    dac: np.ndarray
    ddc: np.ndarray
    ep: np.ndarray
    ttc: np.ndarray
    comfort: np.ndarray
    score: np.ndarray
    progress: np.ndarray  # m along the centreline, >= 0
    collision_step: np.ndarray  # first at-fault collision (T = none)
    ttc_step: np.ndarray  # first TTC infraction (T = none)
    oncoming_progress: np.ndarray  # m: max over 1 s windows
    areas: Areas = field(repr=False)

    def as_dict(self, i: int) -> dict[str, float]:
        return {k: float(getattr(self, k)[i]) for k in ("score", "nc", "dac", "ddc", "ep", "ttc", "comfort")}


def _corners(x, y, yaw, length, width):
    """Box corners (..., 4) x and y, front-left, rear-left, rear-right, front-right."""
    c, s = np.cos(yaw), np.sin(yaw)
    lc, ls, wc, ws = 0.5 * length * c, 0.5 * length * s, 0.5 * width * c, 0.5 * width * s
    return (np.stack([x + lc - ws, x - lc - ws, x - lc + ws, x + lc + ws], axis=-1),
            np.stack([y + ls + wc, y - ls + wc, y - ls - wc, y + ls - wc], axis=-1))
