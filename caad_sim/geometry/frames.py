"""World <-> ego frame transforms. World: x east, y north, yaw CCW from +x. Ego: x forward, y left."""

import numpy as np


def wrap_angle(a):
    """Wrap angles to [-pi, pi)."""
    return (np.asarray(a) + np.pi) % (2.0 * np.pi) - np.pi


def to_ego_frame(xy, ego_x: float, ego_y: float, ego_yaw: float, c: float | None = None,
                 s: float | None = None) -> np.ndarray:
    """World points (..., 2) -> ego frame. c, s: cos and sin of ego_yaw, when the caller has them."""
    xy = np.asarray(xy, dtype=float)
    if c is None or s is None:
        c, s = np.cos(ego_yaw), np.sin(ego_yaw)
    dx = xy[..., 0] - ego_x
    dy = xy[..., 1] - ego_y
    out = np.empty(xy.shape)  # filled column by column: np.stack costs more than the arithmetic here
    out[..., 0] = c * dx + s * dy
    out[..., 1] = -s * dx + c * dy
    return out


def from_ego_frame(xy, ego_x: float, ego_y: float, ego_yaw: float) -> np.ndarray:
    """Ego-frame points (..., 2) -> world frame."""
    xy = np.asarray(xy, dtype=float)
    c, s = np.cos(ego_yaw), np.sin(ego_yaw)
    return np.stack([ego_x + c * xy[..., 0] - s * xy[..., 1], ego_y + s * xy[..., 0] + c * xy[..., 1]], axis=-1)
