"""The map as the scorer asks it: lanes, the drivable area and intersections as polygons, classified
once per map on a grid (`PolygonSet`), and where each ego box stands (`ego_areas`)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely

from caad_sim.geometry.polyline import Polyline
from caad_sim.metrics.pdms.base import Areas, EgoTrajectories, _corners


class PolygonSet:
    """Which of a few polygons contain each of many points, exactly as shapely says (a point on a
    boundary is outside). A grid of `cell` m is classified once: cells wholly inside a polygon,
    cells its boundary crosses; only points in the latter go to shapely. Membership comes back
    bit-packed, one bit per polygon, (..., words) uint64."""

    def __init__(self, polygons, cell: float = 0.5):
        self.polygons = list(polygons)
        n = len(self.polygons)
        self.words = max(1, -(-n // 64))
        self.cell = float(cell)
        for p in self.polygons:
            shapely.prepare(p)
        if n == 0:
            self.origin, self.shape = np.zeros(2), (0, 0)
            self.full = self.part = np.zeros((0, self.words), np.uint64)
            return
        b = shapely.bounds(np.array(self.polygons, dtype=object))
        self.origin = np.floor(b[:, :2].min(axis=0)) - self.cell
        nx, ny = (np.ceil((b[:, 2:].max(axis=0) - self.origin) / self.cell) + 1).astype(int)
        self.shape = (int(ny), int(nx))
        self.full = np.zeros((ny * nx, self.words), np.uint64)
        self.part = np.zeros((ny * nx, self.words), np.uint64)
        # a cell is inside a polygon when its centre lies in the polygon eroded by the cell's half
        # diagonal, and on its boundary when the centre lies within that much of it; the margin
        # covers buffer()'s polygonal arcs (their chords sit 2 % of the radius inside the arc)
        r = 0.5 * np.sqrt(2.0) * self.cell * 1.05 + 1e-9
        for k, (p, (x0, y0, x1, y1)) in enumerate(zip(self.polygons, b)):
            i0, j0 = np.floor((np.array([x0, y0]) - self.origin) / self.cell).astype(int)
            i1, j1 = np.floor((np.array([x1, y1]) - self.origin) / self.cell).astype(int)
            gi, gj = np.meshgrid(np.arange(i0, i1 + 1), np.arange(j0, j1 + 1))
            ii, jj = gi.ravel(), gj.ravel()
            cx, cy = self.origin[0] + (ii + 0.5) * self.cell, self.origin[1] + (jj + 0.5) * self.cell
            grown, shrunk = p.buffer(r), p.buffer(-r)
            shapely.prepare(grown)
            shapely.prepare(shrunk)
            near = shapely.contains_xy(grown, cx, cy)
            inside = near & shapely.contains_xy(shrunk, cx, cy)
            bit, w = np.uint64(1 << (k % 64)), k // 64
            idx = jj * nx + ii
            self.full[idx[inside], w] |= bit
            self.part[idx[near & ~inside], w] |= bit

    def bits(self, indices) -> np.ndarray:
        """(words,) uint64 with the bits of these polygons set."""
        out = np.zeros(self.words, np.uint64)
        for k in indices:
            out[int(k) // 64] |= np.uint64(1 << (int(k) % 64))
        return out

    def masks(self, x, y, wanted: np.ndarray | None = None) -> np.ndarray:
        """(..., words) membership of the points; with `wanted` (words,), only those polygons'
        bits are exact (the others may be missing where a boundary crosses the point's cell)."""
        x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
        shape = x.shape
        x, y = x.ravel(), y.ravel()
        if not self.polygons:
            return np.zeros((*shape, self.words), np.uint64)
        ny, nx = self.shape
        i = np.floor((x - self.origin[0]) / self.cell).astype(np.int64)
        j = np.floor((y - self.origin[1]) / self.cell).astype(np.int64)
        ok = (i >= 0) & (i < nx) & (j >= 0) & (j < ny)  # outside the grid: outside every polygon
        cell = j * nx + i
        cell[~ok] = 0
        out = self.full[cell]
        part = self.part[cell]
        out[~ok] = 0
        part[~ok] = 0
        if wanted is not None:
            part &= wanted
        for w in range(self.words):
            pending = np.flatnonzero(part[:, w])
            for k in range(64 * w, min(64 * (w + 1), len(self.polygons))):
                bit = np.uint64(1 << (k % 64))
                if wanted is not None and not wanted[w] & bit:
                    continue
                sel = pending[(part[pending, w] & bit) != 0]
                if len(sel):
                    hit = shapely.contains_xy(self.polygons[k], x[sel], y[sel])
                    out[sel[hit], w] |= bit
        return out.reshape(*shape, self.words)


@dataclass(frozen=True)
class PDMMap:
    """The map as the scorer asks it, one PolygonSet of every region: the lanes (NAVSIM's LANE
    and LANE_CONNECTOR), the drivable area and the intersections, with the bits of each kind and
    of the on-route lanes; and the centreline that progress is measured on."""

    regions: PolygonSet
    lane_bits: np.ndarray  # (words,) uint64
    route_bits: np.ndarray
    drivable_bits: np.ndarray
    intersection_bits: np.ndarray
    centreline: Polyline

    @classmethod
    def from_polygons(cls, lanes, on_route, drivable, intersections, centreline, cell: float = 0.5) -> PDMMap:
        lanes, intersections = list(lanes), list(intersections)
        L, J = len(lanes), len(intersections)
        regions = PolygonSet(lanes + [drivable] + intersections, cell)
        return cls(regions, regions.bits(range(L)), regions.bits(np.flatnonzero(np.asarray(on_route, dtype=bool))),
                   regions.bits([L]), regions.bits(range(L + 1, L + 1 + J)), Polyline(np.asarray(centreline, dtype=float)))


def map_parts(map_data, route) -> dict:
    """What PDMMap is built from, out of caad-sim's MapData and Route: each driving lane (junction
    lanes included) as its centreline widened to its width, whether the route runs on it, the
    drivable area, the junctions, and the route as the centreline."""
    lanes = [ln for ln in map_data.lanes.values() if ln.kind == "driving"]
    ids = set(route.lane_ids)
    return {"lanes": [lane_polygon(ln.centreline, ln.width) for ln in lanes], "on_route": [ln.id in ids for ln in lanes],
            "drivable": map_data.drivable_area, "junctions": list(map_data.junctions.values()),
            "centreline": np.asarray(route.points, dtype=float)}


def lane_polygon(centreline, width: float):
    """A lane's area: its centreline widened by half its width each side, cut square at both ends."""
    return shapely.LineString(np.asarray(centreline, dtype=float)).buffer(0.5 * width, cap_style="flat")


def ego_areas(ego: EgoTrajectories, m: PDMMap) -> Areas:
    """Non-drivable: a corner outside the drivable area; oncoming: the centre in no on-route lane;
    in an intersection: the rear axle in one."""
    cx, cy = _corners(ego.x, ego.y, ego.yaw, ego.length, ego.width)  # (B, T, 4)
    non_drivable = ~(m.regions.masks(cx, cy, m.drivable_bits) & m.drivable_bits).any(axis=-1).all(axis=-1)
    oncoming = ~(m.regions.masks(ego.x, ego.y, m.route_bits) & m.route_bits).any(axis=-1)
    rx, ry = ego.rear_axle()
    in_intersection = (m.regions.masks(rx, ry, m.intersection_bits) & m.intersection_bits).any(axis=-1)
    return Areas(ego, m, non_drivable, oncoming, in_intersection, rx, ry)
