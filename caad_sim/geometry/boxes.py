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


def box_clearance(x1, y1, yaw1, len1, wid1, x2, y2, yaw2, len2, wid2) -> np.ndarray:
    """The separating axis test on the four box axes as a distance, elementwise over broadcast
    arrays: the largest gap between the two boxes' projections on one of those axes. Positive:
    the boxes are apart by at least that much; zero or less: they overlap (exact for rectangles)."""
    c1, s1, c2, s2 = np.cos(yaw1), np.sin(yaw1), np.cos(yaw2), np.sin(yaw2)
    dx, dy = x2 - x1, y2 - y1
    h1l, h1w, h2l, h2w = 0.5 * len1, 0.5 * wid1, 0.5 * len2, 0.5 * wid2
    # |cos| and |sin| of the angle between the two boxes' axes
    ac, as_ = np.abs(c1 * c2 + s1 * s2), np.abs(s1 * c2 - c1 * s2)
    gap = np.abs(dx * c1 + dy * s1) - (h1l + h2l * ac + h2w * as_)  # box 1's long axis
    gap = np.maximum(gap, np.abs(-dx * s1 + dy * c1) - (h1w + h2l * as_ + h2w * ac))  # box 1's short axis
    gap = np.maximum(gap, np.abs(dx * c2 + dy * s2) - (h2l + h1l * ac + h1w * as_))  # box 2's long axis
    return np.maximum(gap, np.abs(-dx * s2 + dy * c2) - (h2w + h1l * as_ + h1w * ac))  # box 2's short axis


def boxes_overlap(x1, y1, yaw1, len1, wid1, x2, y2, yaw2, len2, wid2) -> np.ndarray:
    """Whether oriented boxes overlap, elementwise over broadcast arrays (no shapely objects on the hot path)."""
    return box_clearance(x1, y1, yaw1, len1, wid1, x2, y2, yaw2, len2, wid2) <= 0.0
