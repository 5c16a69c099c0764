"""Line of sight in the ground plane: which points a sensor at one origin sees past a few boxes.

Each sight line is clipped against each box in the box's own frame (the slab method), all pairs
at once in numpy: shapely's predicates give the same answer (tests/test_geometry.py holds them
against each other) but take about 30 µs a pair, too slow for every Observation."""

import numpy as np

MIN_INSIDE = 1e-3  # m of a sight line inside a box before it counts as blocked (a graze does not)


def sight_blocked(origin, points: np.ndarray, x, y, yaw, length, width) -> np.ndarray:
    """(n, m) bool: whether the segment from `origin` to each of the n `points` runs through the
    inside of box j of the m boxes (centre, heading, size arrays). A segment that only touches a
    box's edge is not blocked, so a target standing against an occluder stays visible."""
    points = np.asarray(points, dtype=float).reshape(-1, 2)
    x, y, yaw, length, width = (np.atleast_1d(np.asarray(v, dtype=float)) for v in (x, y, yaw, length, width))
    x, y, yaw, length, width = np.broadcast_arrays(x, y, yaw, length, width)
    ox, oy = float(origin[0]), float(origin[1])
    c, s = np.cos(yaw)[None, :], np.sin(yaw)[None, :]
    # the segment's start and direction in each box's frame: (n, m)
    sx, sy = (ox - x) * c + (oy - y) * s, -(ox - x) * s + (oy - y) * c
    sx, sy = np.broadcast_to(sx, (len(points), len(x))), np.broadcast_to(sy, (len(points), len(x)))
    dx0, dy0 = points[:, 0:1] - ox, points[:, 1:2] - oy
    dx, dy = dx0 * c + dy0 * s, -dx0 * s + dy0 * c
    t0, t1 = np.zeros(dx.shape), np.ones(dx.shape)
    with np.errstate(divide="ignore", invalid="ignore"):
        for start, d, half in ((sx, dx, 0.5 * length[None, :]), (sy, dy, 0.5 * width[None, :])):
            lo, hi = (-half - start) / d, (half - start) / d
            enter, leave = np.minimum(lo, hi), np.maximum(lo, hi)
            parallel = d == 0.0  # inside this slab for the whole segment, or never
            enter = np.where(parallel, np.where(np.abs(start) < half, -np.inf, np.inf), enter)
            leave = np.where(parallel, np.where(np.abs(start) < half, np.inf, -np.inf), leave)
            t0, t1 = np.maximum(t0, enter), np.minimum(t1, leave)
    seg_len = np.hypot(dx0, dy0)
    return (t1 - t0) * seg_len > MIN_INSIDE
