"""World <-> ego frame transforms. World: x east, y north, yaw CCW from +x. Ego: x forward, y left."""

import numpy as np


def wrap_angle(a):
    """Wrap angles to [-pi, pi)."""
    return (np.asarray(a) + np.pi) % (2.0 * np.pi) - np.pi


def to_ego_frame(xy, ego_x: float, ego_y: float, ego_yaw: float) -> np.ndarray:
    """World points (..., 2) -> ego frame."""
    xy = np.asarray(xy, dtype=float)
    c, s = np.cos(ego_yaw), np.sin(ego_yaw)
    dx = xy[..., 0] - ego_x
    dy = xy[..., 1] - ego_y
    return np.stack([c * dx + s * dy, -s * dx + c * dy], axis=-1)


def from_ego_frame(xy, ego_x: float, ego_y: float, ego_yaw: float) -> np.ndarray:
    """Ego-frame points (..., 2) -> world frame."""
    xy = np.asarray(xy, dtype=float)
    c, s = np.cos(ego_yaw), np.sin(ego_yaw)
    return np.stack([ego_x + c * xy[..., 0] - s * xy[..., 1], ego_y + s * xy[..., 0] + c * xy[..., 1]], axis=-1)
