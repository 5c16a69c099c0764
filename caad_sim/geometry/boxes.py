"""Oriented bounding boxes. Corners are ordered front-left, rear-left, rear-right, front-right."""

import numpy as np
import shapely

_CORNER_SIGNS = np.array([[1.0, 1.0], [-1.0, 1.0], [-1.0, -1.0], [1.0, -1.0]])


def box_corners(x, y, yaw, length, width) -> np.ndarray:
    """Corners (..., 4, 2) of boxes centred at (x, y) with heading yaw."""
    x, y, yaw, length, width = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (x, y, yaw, length, width)))
    half = np.stack([0.5 * length, 0.5 * width], axis=-1)[..., None, :] * _CORNER_SIGNS  # (..., 4, 2)
    c, s = np.cos(yaw)[..., None], np.sin(yaw)[..., None]
    cx = x[..., None] + c * half[..., 0] - s * half[..., 1]
    cy = y[..., None] + s * half[..., 0] + c * half[..., 1]
    return np.stack([cx, cy], axis=-1)


def box_polygons(x, y, yaw, length, width) -> np.ndarray:
    """Shapely polygons for boxes, one per element."""
    corners = box_corners(x, y, yaw, length, width)
    flat = corners.reshape(-1, 4, 2)
    polys = shapely.polygons(np.concatenate([flat, flat[:, :1]], axis=1))
    return polys.reshape(corners.shape[:-2])


def boxes_intersect(ego_box, x, y, yaw, length, width) -> np.ndarray:
    """Which of the boxes (x, y, yaw, length, width arrays) intersect one ego box (a shapely polygon)."""
    if np.size(x) == 0:
        return np.zeros(0, dtype=bool)
    return shapely.intersects(ego_box, box_polygons(x, y, yaw, length, width))
