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


def project(points: np.ndarray, s_at: np.ndarray, xy, extend: bool = False):
    """Polyline.project on a polyline given by its points and the arc coordinate of each point
    (its own length, or another path's coordinate such as the route's s on a resampled piece)."""
    xy = np.asarray(xy, dtype=float)
    flat = xy.reshape(-1, 2)
    # (points, segments) arrays of x and y apart: numpy is slow on reductions over a last axis of 2,
    # and this runs for every forecast sample of every agent on every step
    ax, ay = points[:-1, 0], points[:-1, 1]
    dx, dy = points[1:, 0] - ax, points[1:, 1] - ay
    seg_len2 = np.maximum(dx * dx + dy * dy, 1e-12)
    rx = flat[:, :1] - ax[None]
    ry = flat[:, 1:] - ay[None]
    t_raw = (rx * dx + ry * dy) / seg_len2
    t = np.clip(t_raw, 0.0, 1.0)
    ex, ey = rx - t * dx, ry - t * dy
    dist2 = ex * ex + ey * ey
    k = np.argmin(dist2, axis=1)
    rows = np.arange(len(flat))
    seg_len = np.sqrt(seg_len2[k])
    s = s_at[k] + t[rows, k] * seg_len
    cross = dx[k] * ry[rows, k] - dy[k] * rx[rows, k]
    lateral = np.sign(cross) * np.sqrt(dist2[rows, k])
    if extend:
        last = len(dx) - 1
        for j, beyond in ((0, (k == 0) & (t_raw[:, 0] < 0.0)), (last, (k == last) & (t_raw[:, last] > 1.0))):
            if np.any(beyond):
                s[beyond] = s_at[j] + t_raw[beyond, j] * seg_len[beyond]
                lateral[beyond] = cross[beyond] / seg_len[beyond]
    return s.reshape(xy.shape[:-1]), lateral.reshape(xy.shape[:-1])
