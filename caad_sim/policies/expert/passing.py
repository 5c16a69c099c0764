"""Which lateral targets the expert tries this step, and passing through the oncoming lane on a
two-way road (the TwoWays types): find the obstacle that will not move, wait for a gap in the
oncoming traffic that is long enough, keep that gap once found, then commit to the pass."""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from caad_sim.core.vocab import AgentKind, AgentRole
from caad_sim.geometry.frames import wrap_angle
from caad_sim.policies.expert.context import ExpertMemory, RouteContext, time_to_cover


@dataclass(frozen=True)
class LaneOptions:
    targets: np.ndarray  # (K,) lateral offsets (m, left positive) of the paths to try
    opposite_target: float | None = None  # the oncoming lane's offset, when it is among the targets
    opposite_committed: bool = False  # over in the oncoming lane, beside the obstacle
    # oncoming vehicles that are to stop for our pass: id -> metres they may still drive
    hold: dict[str, float] = field(default_factory=dict)


def lane_options(ctx: RouteContext, index: int, d_ego: float, scene, s_ego: float,
                 memory: ExpertMemory) -> tuple[LaneOptions, ExpertMemory]:
    """PDM-Closed's nudges, the neighbour lanes of our direction, and the oncoming lane when our
    lane is blocked by something that will not move."""
    m = ctx.map
    lane = m.lanes.get(ctx.route.lane_ids[index])
    nudge = ctx.cfg.proposals.nudge
    targets = [0.0, -0.5 * nudge, 0.5 * nudge, -nudge, nudge]
    opposite_target, opposite_committed = None, False
    hold: dict = {}
    if lane is not None and not lane.in_junction:
        if lane.left_neighbour:
            targets.append(m.lanes[lane.left_neighbour].width * 0.5 + lane.width * 0.5)
        else:
            opp = opposite_offset(ctx, index, lane)
            blocked_until = blocked_ahead(ctx, scene, s_ego)
            # over in the oncoming lane after taking a gap (not after creeping there with a nudge)
            committed = opp is not None and d_ego > 0.4 * opp and scene.time <= memory.gap_open_until + 10.0
            if opp is not None and blocked_until:
                clear, hold = opposite_clear(ctx, scene, s_ego, blocked_until)
                if clear:
                    # a gap found is kept for a while: pulling out from a standstill behind the
                    # obstacle takes seconds before we count as committed
                    memory = replace(memory, gap_open_until=scene.time + ctx.cfg.passing.gap_hold_s)
            gap_open = blocked_until is not None and scene.time <= memory.gap_open_until
            if opp is not None and (committed or gap_open):
                targets.append(opp)
                opposite_target = opp
                opposite_committed = committed and blocked_until is not None
            elif opp is not None and blocked_until:
                # waiting for a gap: stay in our lane, well behind the obstacle, rather than nudge
                # up beside it, half in the oncoming lane, where no swerve is left to get round it
                targets = [t for t in targets if t <= 0.0]
        if lane.right_neighbour:
            targets.append(-(m.lanes[lane.right_neighbour].width * 0.5 + lane.width * 0.5))
    if abs(d_ego) > 1.5 and len(targets) == 5 and not any(abs(t - d_ego) < 0.75 for t in targets):
        targets.append(float(d_ego))
    return LaneOptions(np.array(targets), opposite_target, opposite_committed, hold), memory


def opposite_offset(ctx: RouteContext, index: int, lane) -> float | None:
    """Offset of the oncoming lane to our left, if there is one."""
    p, h = ctx.route.points[index], ctx.route.heading[index]
    probe = p + lane.width * np.array([-np.sin(h), np.cos(h)])
    ids, dist, heading = ctx.map.lane_distances(probe, kinds=("driving",))
    k = int(np.argmin(dist))
    if dist[k] < 1.0 and abs(float(wrap_angle(heading[k] - h))) > 2.5:
        return float(lane.width * 0.5 + ctx.map.lanes[ids[k]].width * 0.5)
    return None


def blocked_ahead(ctx: RouteContext, scene, s_ego: float) -> float | None:
    """Route coordinate past the last thing ahead on our lane that will not clear it (parked,
    static, a cyclist; those within 12 m of each other count as one), or None."""
    a = scene.agents
    if len(a) == 0:
        return None
    r = ctx.route
    ends = []
    for k in range(len(a)):
        if not (a.role[k] == AgentRole.PARKED or a.kind[k] in (AgentKind.STATIC, AgentKind.BICYCLE)):
            continue
        if np.hypot(a.x[k] - scene.ego.x, a.y[k] - scene.ego.y) > 60.0:
            continue
        s_k, lat = r.polyline.project(np.array([a.x[k], a.y[k]]))
        if float(s_k) > s_ego and abs(float(lat)) < 2.5:
            ends.append((float(s_k) - 0.5 * a.length[k], float(s_k) + 0.5 * a.length[k]))
    if not ends:
        return None
    ends.sort()
    end = ends[0][1]
    for lo, hi in ends[1:]:
        if lo - end < 12.0:
            end = max(end, hi)
    return end


def opposite_clear(ctx: RouteContext, scene, s_ego: float, s_end: float) -> tuple[bool, dict[str, float]]:
    """Whether every oncoming vehicle either stays out of the overtaking zone (up to `return_m`
    past the last obstacle) until we have driven through it, or is far enough to stop for us
    comfortably short of it, as an oncoming driver does for a car in its lane; and those that are
    to stop, with the metres they may still drive (the forecasts let them stop there). The ones
    found before a vehicle that makes the pass unsafe are kept too."""
    a, r, c = scene.agents, ctx.route, ctx.cfg.passing
    hold: dict[str, float] = {}
    zone_end = s_end + c.return_m
    t_need = time_to_cover(zone_end - s_ego, scene.ego.speed, accel=c.accel, v_max=8.0) + c.spare_s
    for k in range(len(a)):
        if a.kind[k] == AgentKind.PEDESTRIAN or a.role[k] == AgentRole.PARKED:
            continue
        # extended: an oncoming car still beyond the route's end is measured there, not clamped to it
        s_k, lat = r.polyline.project(np.array([a.x[k], a.y[k]]), extend=True)
        j = min(int(s_k), len(r.heading) - 1)
        if not (1.5 < float(lat) < 6.0) or abs(float(wrap_angle(a.yaw[k] - r.heading[j]))) < 2.0:
            continue  # not on the oncoming lane, or not oncoming
        if float(s_k) < s_ego - 0.5 * (scene.ego.length + a.length[k]) - 1.0:
            continue  # already past us
        if float(s_k) <= zone_end:
            return False, hold  # in the zone now
        v_k = max(float(a.speed[k]), 0.1)
        if (float(s_k) - zone_end) / v_k >= t_need:
            continue
        room = float(s_k) - zone_end - c.oncoming_standoff
        if room < v_k * c.oncoming_reaction_s + v_k**2 / (2 * c.oncoming_comfort_decel):
            return False, hold  # it would reach the end of the pass before we are out, and could not stop for us
        hold[str(a.ids[k])] = room
    return True, hold
