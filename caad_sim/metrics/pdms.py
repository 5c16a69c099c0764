"""NAVSIM v1.1's PDM Score and CaAD's continuous training reward, batched over trajectories and time.

One call scores B ego trajectories (41 states at 10 Hz: t0 and 4 s) against the agents' futures
and the map:

- PDMS v1.1 (`pdm_score`): NC (0 / 0.5 / 1 with nuPlan's at-fault rules) and DAC multiply
  `(5·TTC + 5·EP + 2·C) / 12`; DDC is computed and reported with weight 0, as in v1.1.
- CaAD's reward (`caad_reward`, the paper's appendix A): the same decomposition with NC binary,
  DAC the fraction of steps in the drivable area, DD linear between 2 and 6 m of oncoming
  progress (a multiplier), TTC the first infraction step over the horizon and comfort
  min_k exp(-Δ_k / α_k).

Exactness and speed come from two accelerators that change no result: the collisions go through
an axis-aligned broad phase per chunk of steps before the exact separating-axis test of the boxes,
and the point-in-polygon questions (lanes, drivable area, intersections) through a grid classified
once per map, which sends to shapely only the points in cells that a polygon's boundary crosses.
docs/pdms.md lists where this follows NAVSIM's code and the few places it decides otherwise.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np
import shapely
from scipy.signal import savgol_filter

from caad_sim.core.comfort import COMFORT_BOUNDS
from caad_sim.geometry.boxes import boxes_overlap
from caad_sim.geometry.frames import wrap_angle
from caad_sim.geometry.polyline import Polyline
from caad_sim.vehicle.bicycle import BicycleParams

SCAN_WINDOW = 6  # steps scored per pass of the collision and TTC loops


@dataclass(frozen=True)
class PDMParams:
    """NAVSIM v1.1's scorer constants (default_scoring_parameters.yaml and the scorer's code)."""

    dt: float = 0.1
    stopped_speed: float = 5e-2  # m/s: collision typing, a stopped ego or track
    ttc_stopped_speed: float = 5e-3  # m/s: no TTC check below this ego speed
    ttc_steps: tuple[int, ...] = (0, 3, 6, 9)  # projection of the ego box at its speed, in steps
    ahead_deg: float = 30.0  # nuPlan's is_agent_ahead
    behind_deg: float = 150.0  # nuPlan's is_agent_behind
    progress_threshold: float = 5.0  # m: below it every proposal gets EP 1
    ddc_horizon_s: float = 1.0
    ddc_compliance: float = 2.0  # m of oncoming progress in the horizon
    ddc_violation: float = 6.0
    w_ep: float = 5.0
    w_ttc: float = 5.0
    w_comfort: float = 2.0
    w_ddc: float = 0.0  # v1.1: computed, weight 0
    static_collision: float = 0.5  # NC of an at-fault hit on a static object


class PolygonSet:
    """Which of a few polygons contain each of many points, exactly as shapely says (a point on a
    boundary is outside). A grid of `cell` m is classified once: cells wholly inside a polygon,
    cells its boundary crosses; only points in the latter go to shapely. Membership comes back
    bit-packed, one bit per polygon, (..., words) uint64."""

    def __init__(self, polygons, cell: float = 0.5):
        self.polygons = [p for p in polygons]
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
            ii, jj = np.meshgrid(np.arange(i0, i1 + 1), np.arange(j0, j1 + 1))
            ii, jj = ii.ravel(), jj.ravel()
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


@dataclass(frozen=True)
class EgoTrajectories:
    """B simulated ego trajectories, box centre poses at dt steps, t0 first. `accel_lon` and
    `accel_lat` feed the comfort terms (NAVSIM's bicycle model writes a lateral acceleration of 0)."""

    x: np.ndarray  # (B, T)
    y: np.ndarray
    yaw: np.ndarray
    speed: np.ndarray
    accel_lon: np.ndarray
    accel_lat: np.ndarray | None = None
    length: float = BicycleParams().length
    width: float = BicycleParams().width
    rear_to_centre: float = BicycleParams().rear_to_centre  # NAVSIM's reference point is the rear axle
    scene: np.ndarray | None = None  # (B,) int: which of the agents' scenes each trajectory lives in (None: one)

    @property
    def shape(self) -> tuple[int, int]:
        return self.x.shape

    def rear_axle(self) -> tuple[np.ndarray, np.ndarray]:
        return (self.x - self.rear_to_centre * np.cos(self.yaw), self.y - self.rear_to_centre * np.sin(self.yaw))


@dataclass(frozen=True)
class AgentFutures:
    """A agents over at least as many steps as the ego (v1.1 logs 1 s more, for TTC)."""

    x: np.ndarray  # (A, Ta)
    y: np.ndarray
    yaw: np.ndarray
    speed: np.ndarray
    length: np.ndarray  # (A,)
    width: np.ndarray
    is_agent: np.ndarray  # (A,) bool: vehicle, pedestrian or bicycle (NC 0); else a static object (NC 0.5)
    present: np.ndarray | None = None  # (A, Ta) bool: logged at that step (None: always); absent samples never hit
    scene: np.ndarray | None = None  # (A,) int: the scene an agent belongs to; it meets only that scene's trajectories

    def __len__(self) -> int:
        return len(self.length)

    @classmethod
    def empty(cls, steps: int) -> AgentFutures:
        z = np.zeros((0, steps))
        return cls(z, z, z, z, np.zeros(0), np.zeros(0), np.zeros(0, dtype=bool))


@dataclass(frozen=True)
class Areas:
    """Per (trajectory, step): nuPlan's ego-area flags and the rear axle. Whether the box straddles
    lanes is asked only where a collision or TTC hit needs it (`multiple_lanes_at`): the lanes'
    many boundaries make it the dearest question of all."""

    ego: EgoTrajectories = field(repr=False)
    pdm_map: PDMMap = field(repr=False)
    non_drivable: np.ndarray
    oncoming: np.ndarray
    in_intersection: np.ndarray
    rear_x: np.ndarray  # the rear axle, NAVSIM's reference point for ahead and behind
    rear_y: np.ndarray

    def multiple_lanes_at(self, b, t) -> np.ndarray:
        """The corners lie in more than one lane and no lane holds all four, at (b, t) pairs."""
        e, m = self.ego, self.pdm_map
        key, back = np.unique(np.asarray(b) * e.shape[1] + np.asarray(t), return_inverse=True)  # hits share steps
        ub, ut = key // e.shape[1], key % e.shape[1]
        cx, cy = _corners(e.x[ub, ut], e.y[ub, ut], e.yaw[ub, ut], e.length, e.width)
        lane = m.regions.masks(cx, cy, m.lane_bits) & m.lane_bits  # (N, 4, W)
        some = np.bitwise_or.reduce(lane, axis=-2)
        every = np.bitwise_and.reduce(lane, axis=-2)
        return ((np.bitwise_count(some).sum(axis=-1) > 1) & ~every.any(axis=-1))[back.ravel()].reshape(np.shape(b))

    @property
    def multiple_lanes(self) -> np.ndarray:
        """(B, T), for inspection."""
        B, T = self.ego.shape
        b, t = np.meshgrid(np.arange(B), np.arange(T), indexing="ij")
        return self.multiple_lanes_at(b.ravel(), t.ravel()).reshape(B, T)


@dataclass(frozen=True)
class PDMResult:
    nc: np.ndarray  # (B,)
    dac: np.ndarray
    ddc: np.ndarray
    ep: np.ndarray
    ttc: np.ndarray
    comfort: np.ndarray
    score: np.ndarray
    progress: np.ndarray  # m along the centreline, >= 0
    collision_step: np.ndarray  # first at-fault collision (T = none)
    ttc_step: np.ndarray  # first TTC infraction (T = none)
    oncoming_progress: np.ndarray  # m: max over 1 s windows
    areas: Areas = field(repr=False)

    def as_dict(self, i: int) -> dict[str, float]:
        return {k: float(getattr(self, k)[i]) for k in ("score", "nc", "dac", "ddc", "ep", "ttc", "comfort")}


def _corners(x, y, yaw, length, width):
    """Box corners (..., 4) x and y, front-left, rear-left, rear-right, front-right."""
    c, s = np.cos(yaw), np.sin(yaw)
    lc, ls, wc, ws = 0.5 * length * c, 0.5 * length * s, 0.5 * width * c, 0.5 * width * s
    return (np.stack([x + lc - ws, x - lc - ws, x - lc + ws, x + lc + ws], axis=-1),
            np.stack([y + ls + wc, y - ls + wc, y - ls - wc, y + ls - wc], axis=-1))


def ego_areas(ego: EgoTrajectories, m: PDMMap) -> Areas:
    """Non-drivable: a corner outside the drivable area; oncoming: the centre in no on-route lane;
    in an intersection: the rear axle in one."""
    cx, cy = _corners(ego.x, ego.y, ego.yaw, ego.length, ego.width)  # (B, T, 4)
    non_drivable = ~(m.regions.masks(cx, cy, m.drivable_bits) & m.drivable_bits).any(axis=-1).all(axis=-1)
    oncoming = ~(m.regions.masks(ego.x, ego.y, m.route_bits) & m.route_bits).any(axis=-1)
    rx, ry = ego.rear_axle()
    in_intersection = (m.regions.masks(rx, ry, m.intersection_bits) & m.intersection_bits).any(axis=-1)
    return Areas(ego, m, non_drivable, oncoming, in_intersection, rx, ry)


def _overlaps(bx, by, byaw, ego: EgoTrajectories, agents: AgentFutures, agent_step, rows, chunk: int = 8):
    """Overlapping (trajectory, agent, query) triples between ego boxes at queries (B, K) and
    each agent's box at step agent_step[k]. Broad phases: the boxes' bounds over all queries per
    (trajectory, agent), then per chunk of queries, then bounding circles per query; the exact
    separating-axis test last. `rows`: the trajectories' indices in `ego` (their scenes). Sorted by
    trajectory, agent, query."""
    B, K = bx.shape
    A = len(agents)
    none = (np.zeros(0, int),) * 3
    if A == 0 or K == 0:
        return none
    eh = 0.5 * np.hypot(ego.length, ego.width)
    ah = 0.5 * np.hypot(agents.length, agents.width)
    ax, ay = agents.x[:, agent_step], agents.y[:, agent_step]  # (A, K)
    starts = np.arange(0, K, chunk)

    def bounds(u, v, half):  # per chunk (N, C) each, grown by the bounding radius
        lo_u, hi_u = np.minimum.reduceat(u, starts, axis=1), np.maximum.reduceat(u, starts, axis=1)
        lo_v, hi_v = np.minimum.reduceat(v, starts, axis=1), np.maximum.reduceat(v, starts, axis=1)
        return lo_u - half, hi_u + half, lo_v - half, hi_v + half

    e = bounds(bx, by, eh)
    g = bounds(ax, ay, ah[:, None])
    # pairs whose bounds over the whole horizon meet
    pb, pa = np.nonzero((e[0].min(1)[:, None] <= g[1].max(1)[None]) & (g[0].min(1)[None] <= e[1].max(1)[:, None])
                        & (e[2].min(1)[:, None] <= g[3].max(1)[None]) & (g[2].min(1)[None] <= e[3].max(1)[:, None]))
    if ego.scene is not None and agents.scene is not None:  # several scenes in one call: each meets its own
        same = ego.scene[rows][pb] == agents.scene[pa]
        pb, pa = pb[same], pa[same]
    if not len(pb):
        return none
    near = ((e[0][pb] <= g[1][pa]) & (g[0][pa] <= e[1][pb]) & (e[2][pb] <= g[3][pa]) & (g[2][pa] <= e[3][pb]))
    p, c = np.nonzero(near)
    if not len(p):
        return none
    k = (starts[c][:, None] + np.arange(chunk)[None]).ravel()
    b, a = np.repeat(pb[p], chunk), np.repeat(pa[p], chunk)
    keep = k < K
    b, a, k = b[keep], a[keep], k[keep]
    ek, ak = b * K + k, a * K + k  # flat indices into the (B, K) and (A, K) arrays
    ex, ey, gx, gy = bx.ravel()[ek], by.ravel()[ek], ax.ravel()[ak], ay.ravel()[ak]
    dx, dy = ex - gx, ey - gy
    close = dx * dx + dy * dy <= (eh + ah[a]) ** 2
    b, a, k, ek, ex, ey, gx, gy = b[close], a[close], k[close], ek[close], ex[close], ey[close], gx[close], gy[close]
    t = agent_step[k]
    hit = boxes_overlap(ex, ey, byaw.ravel()[ek], ego.length, ego.width,
                        gx, gy, agents.yaw[a, t], agents.length[a], agents.width[a])
    if agents.present is not None:
        hit &= agents.present[a, t]
    return b[hit], a[hit], k[hit]


def _relative_angle(px, py, pyaw, qx, qy):
    """|angle| between a pose's heading and the direction to a point (nuPlan's ahead/behind)."""
    return np.abs(wrap_angle(np.arctan2(qy - py, qx - px) - pyaw))


def _front_bumper_hits(ex, ey, eyaw, ego: EgoTrajectories, ax, ay, ayaw, alen, awid):
    """Whether the segment from the ego's front-left to front-right corner meets the agent's box
    (Liang-Barsky clipping in the agent's frame)."""
    c, s = np.cos(eyaw), np.sin(eyaw)
    fx, fy = ex + 0.5 * ego.length * c, ey + 0.5 * ego.length * s
    p0x, p0y = fx - 0.5 * ego.width * s, fy + 0.5 * ego.width * c
    p1x, p1y = fx + 0.5 * ego.width * s, fy - 0.5 * ego.width * c
    ca, sa = np.cos(ayaw), np.sin(ayaw)

    def local(px, py):
        dx, dy = px - ax, py - ay
        return dx * ca + dy * sa, -dx * sa + dy * ca

    u0, v0 = local(p0x, p0y)
    u1, v1 = local(p1x, p1y)
    du, dv = u1 - u0, v1 - v0
    lo, hi = np.zeros_like(u0), np.ones_like(u0)
    ok = np.ones(u0.shape, dtype=bool)
    for p, q in ((-du, u0 + 0.5 * alen), (du, 0.5 * alen - u0), (-dv, v0 + 0.5 * awid), (dv, 0.5 * awid - v0)):
        parallel = np.abs(p) < 1e-12
        ok &= ~(parallel & (q < 0.0))
        r = np.where(parallel, 0.0, q / np.where(parallel, 1.0, p))
        lo = np.where(~parallel & (p < 0.0), np.maximum(lo, r), lo)
        hi = np.where(~parallel & (p > 0.0), np.minimum(hi, r), hi)
    return ok & (lo <= hi)


def _ignore_rule(b, a, order, fault, skip, ignored):
    """nuPlan's sequential rule over hits (trajectory b, agent a) in loop `order`: a hit that is not
    at fault puts the agent on the trajectory's ignore list (B, A), updated here; at-fault hits
    count until then. `skip`: hits passed over without either. Returns the counted hits."""
    skip = skip | ignored[b, a]
    quiet = ~fault & ~skip
    key = b * ignored.shape[1] + a
    first_quiet = np.full(ignored.size, np.iinfo(np.int64).max)
    np.minimum.at(first_quiet, key[quiet], order[quiet])
    ignored[b[quiet], a[quiet]] = True
    return fault & ~skip & (order < first_quiet[key])


def _collided_at_start(ego: EgoTrajectories, agents: AgentFutures) -> np.ndarray:
    """(A,) tracks that already overlap the ego at t0 (NAVSIM ignores them throughout)."""
    hit = boxes_overlap(ego.x[0, 0], ego.y[0, 0], ego.yaw[0, 0], ego.length, ego.width,
                        agents.x[:, 0], agents.y[:, 0], agents.yaw[:, 0], agents.length, agents.width)
    return hit if agents.present is None else hit & agents.present[:, 0]


def _scan_start(ego: EgoTrajectories, agents: AgentFutures):
    """A loop's start: every score 1, no first step (T), and each trajectory's ignore list (B, A)
    holding the tracks that overlap the ego at t0."""
    B, T = ego.shape
    ignored = np.zeros((B, len(agents)), dtype=bool)
    if len(agents):
        ignored[:, _collided_at_start(ego, agents)] = True
    return np.ones(B), np.full(B, T), ignored


def _windows(T: int):
    """NAVSIM loops over the steps in order; we take them SCAN_WINDOW at a time, so that a
    trajectory whose score can fall no further leaves the later windows."""
    return [np.arange(t0, min(t0 + SCAN_WINDOW, T)) for t0 in range(0, T, SCAN_WINDOW)]


def no_collision(ego: EgoTrajectories, agents: AgentFutures, areas: Areas, p: PDMParams):
    """(B,) NC in {0, 0.5, 1} and (B,) first at-fault step (T = none)."""
    B, T = ego.shape
    nc, step, ignored = _scan_start(ego, agents)
    if not len(agents):
        return nc, step
    rx, ry = areas.rear_x, areas.rear_y
    for ts in _windows(T):
        rows = np.flatnonzero(nc > 0.0)  # at 0 it is final, and its first step known
        if not len(rows):
            break
        cut = np.ix_(rows, ts)
        b, a, k = _overlaps(ego.x[cut], ego.y[cut], ego.yaw[cut], ego, agents, ts, rows)
        if not len(b):
            continue
        b, k = rows[b], ts[k]
        stopped_ego = ego.speed[b, k] <= p.stopped_speed
        stopped_track = ~agents.is_agent[a] | (agents.speed[a, k] <= p.stopped_speed)
        behind = _relative_angle(rx[b, k], ry[b, k], ego.yaw[b, k], agents.x[a, k], agents.y[a, k]) > np.deg2rad(p.behind_deg)
        front = _front_bumper_hits(ego.x[b, k], ego.y[b, k], ego.yaw[b, k], ego, agents.x[a, k], agents.y[a, k],
                                   agents.yaw[a, k], agents.length[a], agents.width[a])
        active = ~stopped_ego & ~stopped_track & ~behind
        lateral = active & ~front
        fault = (~stopped_ego & stopped_track) | (active & front) | (
            lateral & (areas.non_drivable[b, k] | areas.multiple_lanes_at(b, k)))
        counted = _ignore_rule(b, a, k, fault, np.zeros(len(b), dtype=bool), ignored)
        value = np.where(agents.is_agent[a], 0.0, p.static_collision)
        np.minimum.at(nc, b[counted], value[counted])
        np.minimum.at(step, b[counted], k[counted])
    return nc, step


def time_to_collision(ego: EgoTrajectories, agents: AgentFutures, areas: Areas, p: PDMParams):
    """(B,) TTC in {0, 1} and the first infraction step: the ego box pushed ahead at its speed for
    each of ttc_steps against the agents then; a hit counts when the agent is ahead, or when the
    ego straddles lanes, leaves the drivable area or is in an intersection and the agent is not
    behind. Steps whose projection runs past the agents' log are not checked."""
    B, T = ego.shape
    Ta = agents.x.shape[1]
    J = len(p.ttc_steps)
    ttc, step, ignored = _scan_start(ego, agents)
    if not len(agents):
        return ttc, step
    steps = np.array(p.ttc_steps)
    step_x, step_y = ego.speed * np.cos(ego.yaw), ego.speed * np.sin(ego.yaw)
    rx, ry = areas.rear_x, areas.rear_y
    for ts in _windows(T):
        rows = np.flatnonzero(ttc > 0.0)
        if not len(rows):
            break
        # queries projection-major, so that a chunk of them is a short stretch of one projection;
        # NAVSIM's loop order (step, then projection) decides which hit puts an agent on the ignore list
        t_q, j_q = np.tile(ts, J), np.repeat(np.arange(J), len(ts))
        t_of = t_q + steps[j_q]
        keep = t_of < Ta
        t_q, j_q, t_of = t_q[keep], j_q[keep], t_of[keep]
        cut = np.ix_(rows, t_q)
        shift = steps[j_q] * p.dt
        bx, by = ego.x[cut] + step_x[cut] * shift, ego.y[cut] + step_y[cut] * shift
        b, a, k = _overlaps(bx, by, ego.yaw[cut], ego, agents, t_of, rows)
        if not len(b):
            continue
        b, t, ta = rows[b], t_q[k], t_of[k]
        ang = _relative_angle(rx[b, t], ry[b, t], ego.yaw[b, t], agents.x[a, ta], agents.y[a, ta])
        ahead, behind = ang < np.deg2rad(p.ahead_deg), ang > np.deg2rad(p.behind_deg)
        exposed = areas.non_drivable[b, t] | areas.in_intersection[b, t] | areas.multiple_lanes_at(b, t)
        fault = ahead | (exposed & ~behind)
        counted = _ignore_rule(b, a, t * J + j_q[k], fault, ego.speed[b, t] < p.ttc_stopped_speed, ignored)
        ttc[b[counted]] = 0.0
        np.minimum.at(step, b[counted], t[counted])
    return ttc, step


def oncoming_progress(ego: EgoTrajectories, areas: Areas, p: PDMParams) -> np.ndarray:
    """(B,) the most centre travel in oncoming lanes within any window of ddc_horizon_s."""
    d = np.zeros(ego.shape)
    d[:, 1:] = np.hypot(np.diff(ego.x, axis=1), np.diff(ego.y, axis=1))
    d = np.where(areas.oncoming, d, 0.0)
    h = int(round(p.ddc_horizon_s / p.dt))
    c = np.concatenate([np.zeros((d.shape[0], 1)), np.cumsum(d, axis=1)], axis=1)
    idx = np.arange(d.shape[1])
    window = c[:, idx + 1] - c[:, np.maximum(idx - h, 0)]  # steps max(0, t-h) .. t
    return window.max(axis=1)


def progress(ego: EgoTrajectories, m: PDMMap) -> np.ndarray:
    """(B,) metres along the centreline from the first to the last centre, at least 0."""
    s, _ = m.centreline.project(np.stack([ego.x[:, [0, -1]], ego.y[:, [0, -1]]], -1))
    return np.maximum(s[:, 1] - s[:, 0], 0.0)


@lru_cache(maxsize=32)
def _savgol_matrix(T: int, window: int, poly: int, deriv: int, dt: float) -> np.ndarray:
    """scipy's savgol_filter (edges fitted, mode 'interp') over T samples as the (T, T) linear map
    it is: one matrix product filters a whole batch."""
    return savgol_filter(np.eye(T), window_length=window, polyorder=poly, deriv=deriv, delta=dt, axis=0)


def comfort_signals(ego: EgoTrajectories, dt: float) -> dict[str, np.ndarray]:
    """NAVSIM v1.1's comfort signals (B, T): Savitzky-Golay fits as its pdm_comfort_metrics does
    (accelerations over the whole horizon, jerks from accelerations smoothed over 8 steps, yaw
    rate and acceleration over 5 steps), accelerations rounded to 8 decimals."""
    T = ego.shape[1]
    ay = ego.accel_lat if ego.accel_lat is not None else np.zeros(ego.shape)

    def smooth(x, window, poly=2):
        return np.round(x @ _savgol_matrix(T, min(window, T), poly, 0, dt).T, 8)

    def deriv(x, window, poly, order):
        return x @ _savgol_matrix(T, min(window, T), poly, order, dt).T

    heading = np.unwrap(ego.yaw, axis=-1)
    return {
        "lon_accel": smooth(ego.accel_lon, T),
        "lat_accel": smooth(ay, T),
        "jerk": deriv(smooth(np.hypot(ego.accel_lon, ay), 8), T, 2, 1),
        "lon_jerk": deriv(smooth(ego.accel_lon, 8), T, 2, 1),
        "yaw_rate": deriv(heading, 5, 2, 1),
        "yaw_accel": deriv(heading, 5, 3, 2),
    }


def comfortable(signals: dict[str, np.ndarray]) -> np.ndarray:
    """(B,) 1 where every signal keeps strictly within its bounds at every step."""
    ok = [((signals[k] > lo) & (signals[k] < hi)).all(axis=-1) for k, (lo, hi) in COMFORT_BOUNDS.items()]
    return np.all(ok, axis=0).astype(float)


def comfort_continuous(signals: dict[str, np.ndarray]) -> np.ndarray:
    """(B,) CaAD's comfort: min over the signals of exp(-Δ/α), Δ the largest excess over a bound and
    α that bound's magnitude (a signal at twice its bound scores e^-1)."""
    worst = np.zeros(next(iter(signals.values())).shape[0])
    for k, (lo, hi) in COMFORT_BOUNDS.items():
        x = signals[k]
        excess = np.maximum(np.maximum((x - hi) / abs(hi), (lo - x) / abs(lo)), 0.0).max(axis=-1)
        worst = np.maximum(worst, excess)
    return np.exp(-worst)


def _normalised_progress(raw, multiplier, groups, threshold):
    """EP: progress over the best multiplier-masked progress of the trajectory's group; a group
    whose best is under the threshold gets 1 (0 where the multiplier is 0)."""
    masked = raw * multiplier
    g = np.zeros(len(raw), dtype=int) if groups is None else np.unique(groups, return_inverse=True)[1]
    best = np.zeros(g.max() + 1 if len(g) else 0)
    np.maximum.at(best, g, masked)
    top = best[g]
    return np.where(top > threshold, masked / np.where(top > threshold, top, 1.0), np.where(multiplier == 0.0, 0.0, 1.0))


def _score_parts(ego, agents, m, p):
    if agents.x.shape[1] < ego.shape[1]:
        raise ValueError(f"agent futures have {agents.x.shape[1]} steps, fewer than the ego's {ego.shape[1]}")
    areas = ego_areas(ego, m)
    nc, coll_step = no_collision(ego, agents, areas, p)
    ttc, ttc_step = time_to_collision(ego, agents, areas, p)
    return areas, nc, coll_step, ttc, ttc_step, oncoming_progress(ego, areas, p), progress(ego, m), comfort_signals(ego, p.dt)


def pdm_score(ego: EgoTrajectories, agents: AgentFutures, m: PDMMap, p: PDMParams = PDMParams(),
              groups: np.ndarray | None = None) -> PDMResult:
    """NAVSIM v1.1's PDMS of each trajectory; EP is normalised within each group (default: the
    whole batch, as NAVSIM scores [PDM-Closed, agent] together)."""
    areas, nc, coll_step, ttc, ttc_step, onc, raw, sig = _score_parts(ego, agents, m, p)
    dac = (~areas.non_drivable.any(axis=1)).astype(float)
    ddc = np.select([onc < p.ddc_compliance, onc < p.ddc_violation], [1.0, 0.5], 0.0)
    multi = nc * dac
    ep = _normalised_progress(raw, multi, groups, p.progress_threshold)
    c = comfortable(sig)
    weighted = (p.w_ttc * ttc + p.w_ep * ep + p.w_comfort * c + p.w_ddc * ddc) / (p.w_ttc + p.w_ep + p.w_comfort + p.w_ddc)
    return PDMResult(nc, dac, ddc, ep, ttc, c, multi * weighted, raw, coll_step, ttc_step, onc, areas)


def caad_reward(ego: EgoTrajectories, agents: AgentFutures, m: PDMMap, p: PDMParams = PDMParams(),
                groups: np.ndarray | None = None) -> PDMResult:
    """CaAD's continuous training reward (appendix A): NC binary, DAC the in-area fraction of
    steps 1..T, DD linear from 1 at 2 m to 0 at 6 m of oncoming progress, TTC the first
    infraction step over the horizon, comfort min_k exp(-Δ_k/α_k); NC·DAC·DD times
    (5·EP + 5·TTC + 2·C)/12, EP normalised within each group (its G rollouts)."""
    areas, nc, coll_step, ttc, ttc_step, onc, raw, sig = _score_parts(ego, agents, m, p)
    T = ego.shape[1] - 1
    nc = (nc == 1.0).astype(float)
    dac = 1.0 - areas.non_drivable[:, 1:].mean(axis=1)
    dd = np.clip(1.0 - (onc - p.ddc_compliance) / (p.ddc_violation - p.ddc_compliance), 0.0, 1.0)
    ttc = np.minimum(ttc_step, T) / T
    multi = nc * dac * dd
    ep = _normalised_progress(raw, multi, groups, p.progress_threshold)
    c = comfort_continuous(sig)
    weighted = (p.w_ttc * ttc + p.w_ep * ep + p.w_comfort * c) / (p.w_ttc + p.w_ep + p.w_comfort)
    return PDMResult(nc, dac, dd, ep, ttc, c, multi * weighted, raw, coll_step, ttc_step, onc, areas)
