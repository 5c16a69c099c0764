"""Kinematic bicycle model about the vehicle centre, vectorised so the expert can roll out many
proposals with the very model that moves the ego.

Actuators are not ideal: acceleration follows its command through a first-order lag (tau 0.2 s, as
nuPlan's and NAVSIM's bicycle models) and the steering angle is rate-limited.
"""

from dataclasses import dataclass, replace

import numpy as np

from caad_sim import EGO_LENGTH, EGO_WIDTH


@dataclass(frozen=True)
class BicycleParams:
    length: float = EGO_LENGTH
    width: float = EGO_WIDTH
    wheelbase: float = 2.85
    max_accel: float = 3.0  # m/s^2
    max_decel: float = 8.0  # m/s^2 (full braking)
    max_steer: float = 0.7  # rad, road-wheel angle
    max_steer_rate: float = 0.7  # rad/s
    accel_tau: float = 0.2  # s

    @property
    def rear_to_centre(self) -> float:
        return 0.5 * self.wheelbase


Values = float | np.ndarray  # one vehicle's scalar, or a batch's array


@dataclass(frozen=True)
class BicycleState:
    """Scalars for the ego, or equally shaped arrays for a batch of rollouts."""

    x: Values
    y: Values
    yaw: Values
    speed: Values
    steer: Values
    accel: Values  # realised longitudinal acceleration
    yaw_rate: Values = 0.0
    lat_accel: Values = 0.0


class BicycleModel:
    def __init__(self, params: BicycleParams | None = None):
        self.params = params or BicycleParams()

    def step(self, state: BicycleState, accel_cmd, steer_cmd, dt: float) -> BicycleState:
        p = self.params
        # np.minimum(np.maximum()) is np.clip without its dispatch cost (this runs 40 times a rollout)
        accel_cmd = np.minimum(np.maximum(accel_cmd, -p.max_decel), p.max_accel)
        steer_cmd = np.minimum(np.maximum(steer_cmd, -p.max_steer), p.max_steer)
        alpha = 1.0 - np.exp(-dt / p.accel_tau)
        accel = state.accel + alpha * (accel_cmd - state.accel)
        rate = p.max_steer_rate * dt
        steer = state.steer + np.minimum(np.maximum(steer_cmd - state.steer, -rate), rate)
        speed = np.maximum(state.speed + accel * dt, 0.0)
        # A car that has stopped does not roll backwards under a braking command.
        accel = np.where((speed <= 0.0) & (accel < 0.0), 0.0, accel)
        v_mid = 0.5 * (state.speed + speed)
        beta = np.arctan(0.5 * np.tan(steer))  # slip angle at the centre, lr = wheelbase / 2
        yaw_rate = v_mid * np.cos(beta) * np.tan(steer) / p.wheelbase
        yaw_mid = state.yaw + 0.5 * yaw_rate * dt
        x = state.x + v_mid * np.cos(yaw_mid + beta) * dt
        y = state.y + v_mid * np.sin(yaw_mid + beta) * dt
        yaw = state.yaw + yaw_rate * dt
        return BicycleState(x, y, yaw, speed, steer, accel, yaw_rate, speed * yaw_rate)

    @staticmethod
    def teleport(state: BicycleState, **changes) -> BicycleState:
        return replace(state, **changes)
