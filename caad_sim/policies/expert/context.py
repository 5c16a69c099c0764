"""What the expert knows of its route before it drives (`RouteContext`, built once per episode,
frozen) and what it remembers from one step to the next (`ExpertMemory`, passed in and returned).
The forecaster, which keeps the agents' last positions, is the policy's own (`ExpertPolicy.predictor`)
and handed to the steps that forecast."""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np
import shapely

from caad_sim.core.policy import WorldView
from caad_sim.core.progress import stop_lines_on
from caad_sim.core.types import DEFAULT_SPEED_LIMIT, LaneLink, MapData, Route, StopLine
from caad_sim.policies.expert.config import DEFAULT, ExpertConfig


@dataclass(frozen=True)
class RouteContext:
    route: Route
    map: MapData
    curvature: np.ndarray  # (N,) 1/m along the route, smoothed over +-3 m
    speed_limits: np.ndarray  # (N,) m/s of the lane under each route point
    stop_lines: tuple[tuple[float, StopLine], ...]  # (route s, stop line) of the lines on the route, in order
    junctions: tuple[tuple[int, int, LaneLink | None], ...]  # (entry index, exit index, link) in route order
    drivable: shapely.Geometry  # the drivable area with the tolerance, prepared
    cfg: ExpertConfig = DEFAULT  # the expert's tunables
    target_speeds: np.ndarray | None = None  # (N,) target_speed at each route point: what the expert will drive at
    gap_speeds: np.ndarray | None = None  # (N,) the same at gap_lat_accel: what it drives at through a gap in a blind flow
    # the gap plan's last speed profiles and driven path, with their inputs: a waiting ego plans the
    # same ones step after step (gaps.reused)
    repeats: dict = field(default_factory=dict)


@dataclass(frozen=True)
class ExpertMemory:
    """The expert's state between steps; every component returns the memory it leaves."""

    preferred: float = 0.0  # lateral target (m) of the last chosen proposal: lane keeping favours it
    stopped_signs: frozenset[str] = frozenset()  # stop lines at which we have stopped
    committed: frozenset[int] = frozenset()  # junctions (index into RouteContext.junctions) we are on
    gap_open_until: float = -1.0  # s: the oncoming gap found for a pass is ours until then
    gap_start: tuple[float, float] | None = None  # (acceleration held, time of the full-throttle start) of the blind-flow gap plan


def route_context(world: WorldView, cfg: ExpertConfig = DEFAULT) -> RouteContext:
    route, m = world.route, world.map
    hd = np.unwrap(route.heading)
    curv = np.abs(np.gradient(hd, route.s)) if len(route.s) > 2 else np.zeros(len(route.s))
    # smooth curvature over +-3 m so corners of the 1 m polyline do not spike
    curvature = np.convolve(curv, np.ones(7) / 7.0, mode="same")
    stop_lines = stop_lines_on(m, route)
    junctions = []
    inj = route.in_junction
    i = 0
    while i < len(inj):
        if inj[i]:
            j = i
            while j + 1 < len(inj) and inj[j + 1]:
                j += 1
            junctions.append((i, j, m.link_via(route.lane_ids[i])))
            i = j + 1
        else:
            i += 1
    drivable = m.drivable_area.buffer(cfg.reference.drivable_tolerance)
    shapely.prepare(drivable)
    speed_limits = np.array([m.lanes[lid].speed_limit if lid in m.lanes else DEFAULT_SPEED_LIMIT for lid in route.lane_ids])
    ctx = RouteContext(route, m, curvature, speed_limits, tuple(stop_lines), tuple(junctions), drivable, cfg)
    gap_lat = cfg.reference.gap_lat_accel
    return replace(ctx, target_speeds=np.array([target_speed(ctx, i, s) for i, s in enumerate(route.s)]),
                   gap_speeds=np.array([target_speed(ctx, i, s, gap_lat) for i, s in enumerate(route.s)]))


def reference(ctx: RouteContext, s_ego: float):
    """The route from `look_behind` behind the ego to `look_ahead` ahead, every metre: (s, xy,
    heading). Past either end it goes straight on along the end's heading."""
    r, c = ctx.route, ctx.cfg.reference
    s_grid = np.arange(s_ego - c.look_behind, s_ego + c.look_ahead, 1.0)
    xy = np.stack([np.interp(s_grid, r.s, r.points[:, 0]), np.interp(s_grid, r.s, r.points[:, 1])], -1)
    beyond = s_grid > r.s[-1]
    if np.any(beyond):
        h = r.heading[-1]
        xy[beyond] = r.points[-1] + (s_grid[beyond] - r.s[-1])[:, None] * np.array([np.cos(h), np.sin(h)])
    before = s_grid < 0
    if np.any(before):
        h = r.heading[0]
        xy[before] = r.points[0] + (s_grid[before])[:, None] * np.array([np.cos(h), np.sin(h)])
    heading = np.interp(s_grid, r.s, np.unwrap(r.heading))
    return s_grid, xy, heading


def target_speed(ctx: RouteContext, index: int, s_ego: float, lat_accel: float | None = None) -> float:
    """The lane's limit, lowered so that every curve of the next 60 m is taken at `lat_accel`
    (default: the config's `max_lat_accel`)."""
    r = ctx.route
    lat_accel = ctx.cfg.reference.max_lat_accel if lat_accel is None else lat_accel
    ahead = (r.s >= s_ego) & (r.s <= s_ego + 60.0)
    limit = float(ctx.speed_limits[min(index, len(ctx.speed_limits) - 1)])
    if not np.any(ahead):
        return limit
    v_curve = np.sqrt(lat_accel / np.maximum(ctx.curvature[ahead], 1e-4))
    v_curve = np.minimum(v_curve, ctx.speed_limits[ahead])
    reachable = np.sqrt(v_curve**2 + 2.0 * 2.0 * np.maximum(r.s[ahead] - s_ego - 5.0, 0.0))
    return float(max(min(limit, reachable.min()), 2.0))


def time_to_cover(d: float, v: float, accel: float = 2.0, v_max: float = 8.0) -> float:
    """Seconds to drive d metres from speed v, accelerating at `accel` up to v_max."""
    if d <= 0:
        return 0.0
    v = max(v, 0.0)
    t_acc = max((v_max - v) / accel, 0.0)
    d_acc = v * t_acc + 0.5 * accel * t_acc**2
    if d <= d_acc:
        return float((-v + np.sqrt(v * v + 2 * accel * d)) / accel)
    return t_acc + (d - d_acc) / max(v_max, v, 0.1)
