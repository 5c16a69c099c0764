"""Two non-learned baselines that read only the Observation, as a learned policy would.

cruise: follows the route at a fixed speed and ignores everything.
idm:    keeps to the route's lane, follows the leader with IDM, stops at red lights and stop signs,
        never changes lane and never yields at junctions.
"""

from __future__ import annotations

import numpy as np

from caad_sim import EGO_LENGTH, STEP_S
from caad_sim.core.observation import LIGHT_STATES, STOP_KINDS, V1, Observation
from caad_sim.core.policy import TEMPORAL_DT, TRAJECTORY_STEPS, EpisodeInfo, Plan
from caad_sim.policies.idm import IDMParams, idm_accel

LANE_HALF_WIDTH = 1.6  # m: an agent whose centre is this close to the route, plus its half width, is in our lane


def _route_path(obs: Observation) -> np.ndarray:
    pts = obs.route[obs.route_mask]
    return np.vstack([np.zeros((1, 2)), pts[1:]]) if len(pts) > 1 else np.array([[0.0, 0.0], [2.0, 0.0]])


class CruisePolicy:
    name = "cruise"
    privileged = False
    observation_version = V1  # it reads layout 1's fields only; layout 2's would be built for nothing

    def __init__(self, speed: float = 8.0):
        self.speed = speed

    def reset(self, episode: EpisodeInfo) -> None:
        pass

    def act(self, obs: Observation, world=None) -> Plan:
        times = np.arange(1, TRAJECTORY_STEPS + 1) * TEMPORAL_DT
        return Plan.along_path(_route_path(obs), self.speed * times)


class IDMPolicy:
    name = "idm"
    privileged = False
    observation_version = V1  # it reads layout 1's fields only

    def __init__(self, params: IDMParams | None = None):
        self.params = params or IDMParams()
        self._stopped_at: float | None = None  # route distance of the stop line we already stopped at

    def reset(self, episode: EpisodeInfo) -> None:
        self._stopped_at = None

    def _leader(self, obs: Observation, path: np.ndarray):
        """Gap (bumper to bumper) and speed of the nearest agent on the route ahead."""
        from caad_sim.geometry.polyline import Polyline

        now = obs.agents[:, -1]
        valid = obs.agents_mask[:, -1]
        if not np.any(valid):
            return np.inf, 0.0
        poly = Polyline(path)
        s, lat = poly.project(now[valid, :2])
        half_w = 0.5 * now[valid, 6]
        ahead = (s > 0.5) & (s < poly.length - 0.5) & (np.abs(lat) < LANE_HALF_WIDTH + half_w * 0.5)
        if not np.any(ahead):
            return np.inf, 0.0
        k = np.argmin(np.where(ahead, s, np.inf))
        gap = s[k] - 0.5 * now[valid][k, 5] - 0.5 * EGO_LENGTH
        heading = np.arctan2(now[valid][k, 3], now[valid][k, 2])
        return max(gap, 0.0), float(now[valid][k, 4] * max(np.cos(heading), 0.0))

    def _stop_gap(self, obs: Observation, speed: float):
        """Gap to a stop line we must stop at, from the ego's front bumper, or inf."""
        if obs.stop_kind == 0 or obs.stop_distance < 0:
            return np.inf
        front_gap = obs.stop_distance - 0.5 * EGO_LENGTH
        kind = STOP_KINDS[obs.stop_kind]
        if kind == "traffic_light":
            state = LIGHT_STATES[obs.traffic_light]
            comfortable = speed**2 / (2 * self.params.decel) + 1.0
            if state == "red" or (state == "yellow" and front_gap > comfortable):
                return max(front_gap, 0.0)
            return np.inf
        # stop sign: stop once, then go
        if self._stopped_at is not None and abs(self._stopped_at - obs.stop_distance) < 8.0:
            return np.inf
        if speed < 0.1 and front_gap < 3.0:
            self._stopped_at = obs.stop_distance
            return np.inf
        return max(front_gap, 0.0)

    @staticmethod
    def _curve_speed(path: np.ndarray, limit: float) -> float:
        """Slow for the bends ahead: at most sqrt(a_lat / curvature), reachable by braking at 2 m/s^2."""
        if len(path) < 4:
            return limit
        d = np.diff(path, axis=0)
        seg = np.linalg.norm(d, axis=1)
        heading = np.unwrap(np.arctan2(d[:, 1], d[:, 0]))
        curv = np.abs(np.diff(heading)) / np.maximum(0.5 * (seg[1:] + seg[:-1]), 1e-3)
        s = np.cumsum(seg)[:-1]
        v_curve = np.sqrt(2.0 / np.maximum(curv, 1e-4))
        return float(min(limit, np.min(np.sqrt(v_curve**2 + 4.0 * np.maximum(s - 4.0, 0.0)))))

    def act(self, obs: Observation, world=None) -> Plan:
        path = _route_path(obs)
        v0 = max(self._curve_speed(path, float(obs.ego_status[5])), 1.0)
        speed = float(obs.ego_status[0])
        gap, lead_speed = self._leader(obs, path)
        stop_gap = self._stop_gap(obs, speed)
        if stop_gap < gap:
            gap, lead_speed = stop_gap, 0.0
        # Unroll IDM for 4 s at 0.1 s with the obstacle moving at constant speed (3 s plan, 4 s trajectory).
        s, v, dists = 0.0, speed, []
        for k in range(1, round(TRAJECTORY_STEPS * TEMPORAL_DT / STEP_S) + 1):
            a = idm_accel(v, v0, gap - s + lead_speed * k * STEP_S, v - lead_speed, self.params)
            v_new = max(v + a * STEP_S, 0.0)
            s += 0.5 * (v + v_new) * STEP_S
            v = v_new
            if k % 5 == 0:
                dists.append(s)
        return Plan.along_path(path, np.array(dists))
