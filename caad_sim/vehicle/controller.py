"""How a Plan becomes the ego's acceleration and steering (`--controller`):

- `tracker` (the default): executes the plan as planned. The acceleration is the one that, held
  through the actuator's first-order lag, puts the car where the plan's first temporal waypoint
  is at its time. The steering is pure pursuit of the spatial path from the car's centre, the
  point the plan's path traces: the road-wheel angle whose arc (the centre moves at the bicycle's
  slip angle to its heading) runs through the path's point AIM_LEAD_S of speed ahead (at least
  MIN_AIM_M), read off the cubic through the four 2 m samples of the path around it. Solving for
  the angle that is consistent with its own slip angle, rather than taking the slip from the
  present wheels, keeps the steering from ringing step to step. The policy replans every step, so tracking the
  next 0.5 s of each plan tracks the whole plan (docs/policies.md, "The controller's ceiling").
- `hipad`: HiP-AD's Bench2Drive agent, speed from the temporal trajectory's mean over 3 s and
  steering towards a point a second ahead, each through a windowed PID (constants: research
  pdms_caad B.2). It trails a plan that changes speed.

HiP-AD outputs CARLA throttle/brake/steer; the bicycle model takes an acceleration and a road-wheel
angle, so its three mappings are ours (docs/architecture.md, "Controller"):
- throttle in [0, 0.75] maps linearly onto [0, THROTTLE_ACCEL] m/s^2;
- its brake is a boolean, and braking is full braking, as in CARLA;
- steer in [-1, 1] is scaled by the MKZ's maximum steering angle in CARLA (70 degrees).
"""

from __future__ import annotations

from collections import deque

import numpy as np

from caad_sim import STEP_S
from caad_sim.core.policy import TEMPORAL_DT  # s between temporal waypoints
from caad_sim.vehicle.bicycle import BicycleModel, BicycleParams, BicycleState

BRAKE_SPEED = 0.4  # m/s: below this desired speed, brake
BRAKE_RATIO = 1.1  # brake when speed / desired > this
CLIP_DELTA = 0.25  # m/s
MAX_THROTTLE = 0.75
THROTTLE_ACCEL = 2.2  # m/s^2 at full (0.75) throttle
STEER_SCALE = np.deg2rad(70.0)
AIM_TIME_S = 1.0  # look-ahead: current speed x 1 s
MIN_AIM_DIST = 3.0  # m, so that the aim point never collapses onto the car at standstill
DRAG = (0.05, 0.0012)  # rolling and aero drag, m/s^2 and 1/m, felt by the throttle loop
# The tracker's aim on the spatial path. Shorter cuts less of a swerve (the plan is replanned from
# the car every step); longer passes less of a learned plan's step-to-step jitter to the wheels
# (the jitter's pull grows as 1 / aim^2). These two hold both canonical families of
# tests/test_plan_execution.py; 0.2 s and 1 m tracked a clean plan 2x closer but rang at three
# times the old tracker's rate on a jittering one (docs/policies.md, "The controller's ceiling").
AIM_LEAD_S = 0.4  # s of the car's speed
MIN_AIM_M = 1.0  # below 2.5 m/s; 2 m averaged away the start of a pass round a parked car


class WindowPID:
    """HiP-AD's PID: I is the mean of the last n errors, D the last difference, no dt."""

    def __init__(self, kp: float, ki: float, kd: float, n: int):
        self.kp, self.ki, self.kd = kp, ki, kd
        self.window: deque = deque([0.0] * n, maxlen=n)

    def step(self, error: float) -> float:
        self.window.append(error)
        derivative = self.window[-1] - self.window[-2] if len(self.window) >= 2 else 0.0
        return self.kp * error + self.ki * float(np.mean(self.window)) + self.kd * derivative


class HipadController:
    name = "hipad"
    revision = 1  # run.json records it: --resume refuses a folder driven by another revision

    def __init__(self, params: BicycleParams | None = None):
        self.params = params or BicycleParams()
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

    def control(self, temporal, spatial, speed: float, accel: float = 0.0) -> tuple[float, float]:
        """(acceleration m/s^2, road-wheel angle rad, positive left) for the ego at `speed`."""
        desired = self.desired_speed(temporal)
        brake = desired < BRAKE_SPEED or speed / max(desired, 1e-6) > BRAKE_RATIO
        delta = float(np.clip(desired - speed, 0.0, CLIP_DELTA))
        throttle = float(np.clip(self.speed.step(delta), 0.0, MAX_THROTTLE))
        if brake:
            out = -self.params.max_decel if speed > 0 else 0.0
        else:
            out = throttle / MAX_THROTTLE * THROTTLE_ACCEL - DRAG[0] - DRAG[1] * speed**2
        aim = self.aim_point(spatial, speed)
        angle = float(np.arctan2(aim[1], aim[0]) / (np.pi / 2))
        steer = float(np.clip(self.turn.step(angle), -1.0, 1.0)) * STEER_SCALE
        return out, steer


def lag_response(params: BicycleParams, horizon: float, dt: float = STEP_S) -> tuple[float, float]:
    """(A, B): the distance a held acceleration command a_cmd adds over `horizon`, through the
    bicycle's actuator lag and its integration, is A * a_cmd + B * a_now (the motion is linear in
    both while the car keeps moving), read off the bicycle model itself."""
    model = BicycleModel(params)

    def added(a_cmd: float, a_now: float) -> float:
        st = BicycleState(0.0, 0.0, 0.0, 100.0, 0.0, a_now)  # fast enough that it never stops
        for _ in range(round(horizon / dt)):
            st = model.step(st, a_cmd, 0.0, dt)
        return float(st.x) - 100.0 * horizon

    return added(1.0, 0.0), added(0.0, 1.0)


class TrackingController:
    name = "tracker"
    # 1: pure pursuit from the rear axle, 0.5 s of speed ahead (at least 3 m); 2: from the centre,
    # at least 2 m ahead, on a natural spline, whose curvature is nil at the car, so it flattened
    # the start of a plan that turns at once; 3: at least 1 m ahead, on the local cubic
    revision = 3

    def __init__(self, params: BicycleParams | None = None):
        self.params = params or BicycleParams()
        self.lag = lag_response(self.params, TEMPORAL_DT)

    def control(self, temporal, spatial, speed: float, accel: float = 0.0) -> tuple[float, float]:
        """(acceleration m/s^2, road-wheel angle rad, positive left) for the ego at `speed`, whose
        realised acceleration is `accel`."""
        p = self.params
        first = np.asarray(temporal, dtype=float)[0]
        planned = float(np.hypot(*first)) * (1.0 if first[0] >= 0.0 else -1.0)
        a_cmd = (planned - speed * TEMPORAL_DT - self.lag[1] * accel) / self.lag[0]
        out = float(np.clip(a_cmd, -p.max_decel, p.max_accel)) if speed > 0 or a_cmd > 0 else 0.0
        return out, centre_pursuit(spatial, speed, p)


def centre_pursuit(spatial, speed: float, params: BicycleParams) -> float:
    """The road-wheel angle that drives the car's centre (the origin, heading +x) along the
    ego-frame path that starts there and runs through `spatial`."""
    pts = np.vstack([np.zeros((1, 2)), np.asarray(spatial, dtype=float)])
    pts = pts[np.concatenate([[True], np.linalg.norm(np.diff(pts, axis=0), axis=1) > 1e-3])]
    if len(pts) < 2:
        return 0.0
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(pts, axis=0), axis=1))])
    reach = min(max(AIM_LEAD_S * speed, MIN_AIM_M), float(s[-1]))
    aim = local_cubic(s, pts, reach)
    dist = float(np.hypot(*aim))
    if dist < 0.5:
        return 0.0
    return steer_through(float(np.arctan2(aim[1], aim[0])), dist, params)


def local_cubic(s: np.ndarray, pts: np.ndarray, at: float) -> np.ndarray:
    """The point at arc length `at` on the cubic through the four samples around it (fewer where
    the path has fewer): Lagrange's form, exact on a cubic."""
    k = min(max(int(np.searchsorted(s, at)) - 2, 0), max(len(s) - 4, 0))
    xs = s[k:k + 4].tolist()  # plain floats: this runs every step, and the arithmetic is the same
    w = []
    for j, xj in enumerate(xs):
        p = 1.0
        for m, xm in enumerate(xs):
            if m != j:
                p *= (at - xm) / (xj - xm)
        w.append(p)
    return np.array(w) @ pts[k:k + 4]


def steer_through(bearing: float, dist: float, params: BicycleParams) -> float:
    """The road-wheel angle delta whose arc takes the centre through the point at `bearing` and
    `dist`. The centre moves at the slip angle beta = atan(tan(delta) / 2) to the heading (rear axle
    half a wheelbase behind), on a circle of curvature cos(beta) tan(delta) / wheelbase; the arc
    tangent to that motion through the point has curvature 2 sin(bearing - beta) / dist. The
    difference falls as delta grows, so the root is unique; past the steering's reach, its limit."""

    def excess(delta: float) -> float:
        beta = np.arctan(0.5 * np.tan(delta))
        return 2.0 * np.sin(bearing - beta) / dist - np.cos(beta) * np.tan(delta) / params.wheelbase

    from scipy.optimize import brentq  # imported here: ~0.8 s, and only a driving process needs it

    lo, hi = -params.max_steer, params.max_steer
    if excess(lo) <= 0.0:
        return lo
    if excess(hi) >= 0.0:
        return hi
    return float(brentq(excess, lo, hi, xtol=1e-9))


CONTROLLERS: dict[str, type[TrackingController] | type[HipadController]] = {
    "tracker": TrackingController, "hipad": HipadController}
DEFAULT_CONTROLLER = "tracker"


def make_controller(name: str, params: BicycleParams | None = None):
    return CONTROLLERS[name](params)
