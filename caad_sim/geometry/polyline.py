"""Polylines with arc length: resampling, projection and interpolation."""

from dataclasses import dataclass, field

import numpy as np


def _cumulative(points: np.ndarray) -> np.ndarray:
    seg = np.linalg.norm(np.diff(points, axis=0), axis=1)
    return np.concatenate([[0.0], np.cumsum(seg)])


def resample_polyline(points, step: float) -> np.ndarray:
    """Points every `step` metres along the polyline, the last point kept."""
    points = np.asarray(points, dtype=float)
    s = _cumulative(points)
    keep = np.concatenate([[True], np.diff(s) > 1e-9])
    points, s = points[keep], s[keep]
    if len(points) < 2:
        return points.copy()
    n = max(int(np.floor(s[-1] / step)), 1)
    targets = np.concatenate([np.arange(n + 1) * step, [s[-1]]]) if s[-1] - n * step > 1e-6 else np.arange(n + 1) * step
    targets = np.minimum(targets, s[-1])
    return np.stack([np.interp(targets, s, points[:, 0]), np.interp(targets, s, points[:, 1])], axis=-1)


def offset_polyline(points, offset: float) -> np.ndarray:
    """Shift a polyline sideways by `offset` metres (positive = to the left of travel)."""
    points = np.asarray(points, dtype=float)
    heading = polyline_headings(points)
    normal = np.stack([-np.sin(heading), np.cos(heading)], axis=-1)
    return points + offset * normal


def polyline_headings(points: np.ndarray) -> np.ndarray:
    """Heading at each vertex: the direction of the segment leaving it (the last one reuses the previous)."""
    d = np.diff(points, axis=0)
    h = np.arctan2(d[:, 1], d[:, 0])
    return np.concatenate([h, h[-1:]]) if len(h) else np.zeros(len(points))


@dataclass(frozen=True)
class Polyline:
    """A polyline with cumulative arc length `s` and per-vertex heading."""

    points: np.ndarray
    s: np.ndarray = field(init=False)
    heading: np.ndarray = field(init=False)

    def __post_init__(self):
        pts = np.asarray(self.points, dtype=float)
        object.__setattr__(self, "points", pts)
        object.__setattr__(self, "s", _cumulative(pts))
        object.__setattr__(self, "heading", polyline_headings(pts))

    @property
    def length(self) -> float:
        return float(self.s[-1])

    def interpolate(self, s):
        """Points and headings at arc lengths s (clamped to the polyline)."""
        s = np.clip(np.asarray(s, dtype=float), 0.0, self.s[-1])
        x = np.interp(s, self.s, self.points[:, 0])
        y = np.interp(s, self.s, self.points[:, 1])
        idx = np.clip(np.searchsorted(self.s, s, side="right") - 1, 0, len(self.s) - 2)
        return np.stack([x, y], axis=-1), self.heading[idx]

    def project(self, xy, extend: bool = False):
        """Arc length and signed lateral offset (left positive) of points (..., 2) on the polyline.
        Points before its start or past its end are clamped to it; with `extend`, they are measured
        along the first or last segment continued straight on (s < 0 or s > length)."""
        return project(self.points, self.s, xy, extend)


BLOCK = 16  # segments per block of the pruned nearest-segment search
DIRECT_PAIRS = 40_000  # point-segment pairs up to which every pair is measured (the pruning costs more: benchmarks/projection_cost.py)


def _dist2(px, py, ax, ay, dx, dy, seg_len2):
    """Squared distance from points to segments (start a, direction d), elementwise over broadcast arrays."""
    rx, ry = px - ax, py - ay
    t = np.clip((rx * dx + ry * dy) / seg_len2, 0.0, 1.0)
    ex, ey = rx - t * dx, ry - t * dy
    return ex * ex + ey * ey


def _nearest_segment(px, py, ax, ay, dx, dy, seg_len2):
    """Index of the segment nearest to each point, the lowest index among equals: np.argmin over
    every segment's squared distance. Many points on a long polyline (a forecast of every agent
    against the route) measure only the segments of the blocks that can hold the nearest one:
    a block's bounding box is at most as near as any of its segments, so a block whose box lies
    farther than the nearest segment of the point's most promising block is skipped. The
    distances measured are the same floating-point numbers as the direct form's."""

    def dist2(i, j):  # squared distance from the points i to the segments j (index arrays of one shape)
        return _dist2(px[i], py[i], ax[j], ay[j], dx[j], dy[j], seg_len2[j])

    n, m = len(px), len(ax)
    if n * m <= DIRECT_PAIRS:  # the common case: broadcast, no index arrays
        return np.argmin(_dist2(px[:, None], py[:, None], ax, ay, dx, dy, seg_len2), axis=1)
    nb = -(-m // BLOCK)
    ends = np.minimum(np.arange(nb) * BLOCK + BLOCK, m)  # one past each block's last segment
    bx, by = np.append(ax, ax[-1] + dx[-1]), np.append(ay, ay[-1] + dy[-1])  # the vertices
    starts = np.arange(nb) * BLOCK
    lo_x, hi_x = np.minimum.reduceat(bx[:-1], starts), np.maximum.reduceat(bx[:-1], starts)
    lo_y, hi_y = np.minimum.reduceat(by[:-1], starts), np.maximum.reduceat(by[:-1], starts)
    lo_x, hi_x = np.minimum(lo_x, bx[ends]), np.maximum(hi_x, bx[ends])  # each block's last segment ends there
    lo_y, hi_y = np.minimum(lo_y, by[ends]), np.maximum(hi_y, by[ends])
    gx = np.maximum(np.maximum(lo_x[None] - px[:, None], px[:, None] - hi_x[None]), 0.0)
    gy = np.maximum(np.maximum(lo_y[None] - py[:, None], py[:, None] - hi_y[None]), 0.0)
    box2 = gx * gx + gy * gy  # (n, nb): no segment of the block is nearer
    seed = np.argmin(box2, axis=1)
    cols = np.minimum(seed[:, None] * BLOCK + np.arange(BLOCK)[None], m - 1)
    bound = dist2(np.arange(n)[:, None], cols).min(axis=1)
    # rounding slack: a block whose box is as near as the bound, to the last bits, is measured too
    pi, bi = np.nonzero(box2 <= bound[:, None] * (1.0 + 1e-9) + 1e-12)
    seg = (bi[:, None] * BLOCK + np.arange(BLOCK)[None]).ravel()
    pt = np.repeat(pi, BLOCK)
    keep = seg < m
    pt, seg = pt[keep], seg[keep]  # in point order, then segment order
    d = dist2(pt, seg)
    first = np.flatnonzero(np.r_[True, pt[1:] != pt[:-1]])
    best = np.minimum.reduceat(d, first)
    hit = np.flatnonzero(d == np.repeat(best, np.diff(np.r_[first, len(pt)])))
    lowest = hit[np.r_[True, pt[hit][1:] != pt[hit][:-1]]]  # the first equal one of each point
    return seg[lowest]


def project(points: np.ndarray, s_at: np.ndarray, xy, extend: bool = False):
    """Polyline.project on a polyline given by its points and the arc coordinate of each point
    (its own length, or another path's coordinate such as the route's s on a resampled piece)."""
    xy = np.asarray(xy, dtype=float)
    flat = xy.reshape(-1, 2)
    # x and y apart: numpy is slow on reductions over a last axis of 2, and this runs for every
    # forecast sample of every agent on every step
    px, py = flat[:, 0], flat[:, 1]
    ax, ay = points[:-1, 0], points[:-1, 1]
    dx, dy = points[1:, 0] - ax, points[1:, 1] - ay
    seg_len2 = np.maximum(dx * dx + dy * dy, 1e-12)
    k = _nearest_segment(px, py, ax, ay, dx, dy, seg_len2)
    rx, ry = px - ax[k], py - ay[k]
    t_raw = (rx * dx[k] + ry * dy[k]) / seg_len2[k]
    t = np.clip(t_raw, 0.0, 1.0)
    ex, ey = rx - t * dx[k], ry - t * dy[k]
    seg_len = np.sqrt(seg_len2[k])
    s = s_at[k] + t * seg_len
    cross = dx[k] * ry - dy[k] * rx
    lateral = np.sign(cross) * np.sqrt(ex * ex + ey * ey)
    if extend:
        last = len(dx) - 1
        for j, beyond in ((0, (k == 0) & (t_raw < 0.0)), (last, (k == last) & (t_raw > 1.0))):
            if np.any(beyond):
                s[beyond] = s_at[j] + t_raw[beyond] * seg_len[beyond]
                lateral[beyond] = cross[beyond] / seg_len[beyond]
    return s.reshape(xy.shape[:-1]), lateral.reshape(xy.shape[:-1])
