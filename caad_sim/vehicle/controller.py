"""Follows a Plan the way HiP-AD's Bench2Drive agent does: speed from the temporal trajectory,
steering towards the spatial path, each through a windowed PID (constants: research pdms_caad B.2).

HiP-AD outputs CARLA throttle/brake/steer; the bicycle model takes an acceleration and a road-wheel
angle, so the three mappings below are ours (docs/architecture.md, "Controller"):
- throttle in [0, 0.75] maps linearly onto [0, THROTTLE_ACCEL] m/s^2;
- HiP-AD brakes with a boolean; we brake with the deceleration that reaches the plan's speed over
  BRAKE_HORIZON_S, so a plan that asks to stop at a line stops there rather than slamming the brake;
- steer in [-1, 1] is scaled by the MKZ's maximum steering angle in CARLA (70 degrees).
"""

from collections import deque

import numpy as np

TEMPORAL_DT = 0.5  # s between temporal waypoints
BRAKE_SPEED = 0.4  # m/s: below this desired speed, brake
BRAKE_RATIO = 1.1  # brake when speed / desired > this
CLIP_DELTA = 0.25  # m/s
MAX_THROTTLE = 0.75
THROTTLE_ACCEL = 2.2  # m/s^2 at full (0.75) throttle
BRAKE_HORIZON_S = 1.5
MIN_BRAKE = 1.0  # m/s^2
STEER_SCALE = np.deg2rad(70.0)
AIM_TIME_S = 1.0  # look-ahead: current speed x 1 s
MIN_AIM_DIST = 3.0  # m, so that the aim point never collapses onto the car at standstill
DRAG = (0.05, 0.0012)  # rolling and aero drag, m/s^2 and 1/m, felt by the throttle loop


class WindowPID:
    """HiP-AD's PID: I is the mean of the last n errors, D the last difference, no dt."""

    def __init__(self, kp: float, ki: float, kd: float, n: int):
        self.kp, self.ki, self.kd = kp, ki, kd
        self.window: deque = deque([0.0] * n, maxlen=n)

    def step(self, error: float) -> float:
        self.window.append(error)
        derivative = self.window[-1] - self.window[-2] if len(self.window) >= 2 else 0.0
        return self.kp * error + self.ki * float(np.mean(self.window)) + self.kd * derivative


class PlanController:
    def __init__(self):
        self.turn = WindowPID(1.0, 0.75, 0.0, 10)
        self.speed = WindowPID(5.0, 0.5, 1.0, 10)

    @staticmethod
    def desired_speed(temporal: np.ndarray) -> float:
        pts = np.vstack([np.zeros((1, 2)), np.asarray(temporal, dtype=float)])
        return float(np.mean(np.linalg.norm(np.diff(pts, axis=0), axis=1)) / TEMPORAL_DT)

    @staticmethod
    def aim_point(spatial: np.ndarray, speed: float) -> np.ndarray:
        pts = np.vstack([np.zeros((1, 2)), np.asarray(spatial, dtype=float)])
        mids = 0.5 * (pts[1:] + pts[:-1])
        aim_dist = max(speed * AIM_TIME_S, MIN_AIM_DIST)
        k = int(np.argmin(np.abs(np.linalg.norm(mids, axis=1) - aim_dist)))
        return pts[k + 1]

    def control(self, temporal, spatial, speed: float) -> tuple[float, float]:
        """(acceleration m/s^2, road-wheel angle rad, positive left) for the ego at `speed`."""
        desired = self.desired_speed(temporal)
        brake = desired < BRAKE_SPEED or speed / max(desired, 1e-6) > BRAKE_RATIO
        delta = float(np.clip(desired - speed, 0.0, CLIP_DELTA))
        throttle = float(np.clip(self.speed.step(delta), 0.0, MAX_THROTTLE))
        if brake:
            accel = -float(np.clip((speed - desired) / BRAKE_HORIZON_S, MIN_BRAKE, 8.0)) if speed > 0 else 0.0
        else:
            accel = throttle / MAX_THROTTLE * THROTTLE_ACCEL - DRAG[0] - DRAG[1] * speed**2
        aim = self.aim_point(spatial, speed)
        angle = float(np.arctan2(aim[1], aim[0]) / (np.pi / 2))
        steer = float(np.clip(self.turn.step(angle), -1.0, 1.0)) * STEER_SCALE
        return accel, steer
