"""Follows a timed trajectory on the bicycle model, for open-loop scoring (`caad-sim pdms`), where
NAVSIM runs an LQR tracker. HiP-AD's PID (controller.py) steers at a point a second ahead and
takes its speed from the plan's mean over 3 s: in closed loop the policy replans every step and
makes up for it, but held to one 4 s plan it cuts tight corners and stops late. This one tracks
the trajectory where it is at each instant:
- speed: the reference speed 0.3 s ahead, plus the along-track position error;
- steering: pure pursuit from the rear axle to the trajectory's path, 0.5 s of the car's speed
  (at least 3 m) beyond where the car is on it (`pursuit_steer`). The closed-loop controller
  (controller.py) aims shorter and from the centre, because there the policy replans from the
  car every step; here one plan is held while the car drifts off it. Steering on the path, not on the timed point,
  keeps a car that lags behind its plan (a plan that asks for 8 m/s at once) from cutting
  across the corner towards where it should be."""

from __future__ import annotations

import numpy as np

from caad_sim.geometry.polyline import Polyline
from caad_sim.vehicle.bicycle import BicycleModel, BicycleParams, BicycleState

SPEED_LEAD_S = 0.3
SPEED_GAIN = 3.0  # 1/s on the speed error
POSITION_GAIN = 1.0  # 1/s^2 on the along-track position error
AIM_LEAD_S = 0.5
MIN_AIM_M = 3.0


def track_trajectory(times: np.ndarray, points: np.ndarray, start: BicycleState, steps: int, dt: float,
                     params: BicycleParams | None = None) -> np.ndarray:
    """Drive the world-frame trajectory `points` (N, 2) at `times` (N,) (the start first) for
    `steps` steps of dt from `start`; past its end it goes on at its last velocity. Returns
    (6, steps + 1): x, y, yaw, speed, longitudinal and lateral acceleration at each step."""
    params = params or BicycleParams()
    model = BicycleModel(params)
    last_v = (points[-1] - points[-2]) / max(times[-1] - times[-2], 1e-6)
    seg_v = np.linalg.norm(np.diff(points, axis=0), axis=1) / np.maximum(np.diff(times), 1e-6)

    def at(tau):
        inside = np.minimum(tau, times[-1])
        p = np.array([np.interp(inside, times, points[:, 0]), np.interp(inside, times, points[:, 1])])
        return p + last_v * max(tau - times[-1], 0.0)

    def speed_at(tau):
        k = int(np.clip(np.searchsorted(times, tau, side="right") - 1, 0, len(seg_v) - 1))
        return float(seg_v[k]) if tau < times[-1] else float(np.linalg.norm(last_v))

    # the path: the trajectory's points, on past its end along its last heading
    keep = np.concatenate([[True], np.linalg.norm(np.diff(points, axis=0), axis=1) > 1e-3])
    pts = points[keep]
    end_dir = (pts[-1] - pts[-2]) / np.linalg.norm(pts[-1] - pts[-2]) if len(pts) >= 2 else np.array([1.0, 0.0])
    if len(pts) < 2:
        end_dir = np.array([np.cos(start.yaw), np.sin(start.yaw)])
    path = Polyline(np.vstack([pts, pts[-1] + end_dir * 30.0]))
    out = np.zeros((6, steps + 1))
    st = start
    for k in range(steps + 1):
        out[:, k] = (st.x, st.y, st.yaw, st.speed, st.accel, st.lat_accel)
        if k == steps:
            break
        tau = k * dt
        heading = np.array([np.cos(st.yaw), np.sin(st.yaw)])
        along = float((at(tau) - np.array([st.x, st.y])) @ heading)
        accel = SPEED_GAIN * (speed_at(tau + SPEED_LEAD_S) - float(st.speed)) + POSITION_GAIN * along
        steer = pursuit_steer(path, np.array([st.x, st.y]), float(st.yaw), float(st.speed), params)
        st = model.step(st, accel, float(st.steer) if steer is None else steer, dt)
    return out


def pursuit_steer(path: Polyline, xy: np.ndarray, yaw: float, speed: float, params: BicycleParams) -> float | None:
    """Pure pursuit from the rear axle to the point of `path` AIM_LEAD_S of the car's speed (at least
    MIN_AIM_M) beyond where the car is on it: the road-wheel angle, or None when that point is under
    half a metre away (keep the steering as it is)."""
    heading = np.array([np.cos(yaw), np.sin(yaw)])
    rear = xy - params.rear_to_centre * heading
    s_now, _ = path.project(xy)
    target = float(s_now) + max(AIM_LEAD_S * speed, MIN_AIM_M)
    if target <= path.length:
        ahead = np.asarray(path.interpolate(target)[0], dtype=float).reshape(2)
    else:  # past its end, along its last heading
        end, last = path.interpolate(path.length)
        ahead = np.asarray(end, dtype=float).reshape(2) + (target - path.length) * np.array([np.cos(last), np.sin(last)])
    aim = ahead - rear
    ld = float(np.hypot(*aim))
    if ld <= 0.5:
        return None
    alpha = float(np.arctan2(aim[1], aim[0]) - yaw)
    return float(np.arctan2(2.0 * params.wheelbase * np.sin(alpha), ld))
