"""Where the expert must stop this step, and whom it lets go first: red and yellow lights, stop
signs, a junction exit with no room (don't block the box), foes on a junction where we lack the
right of way, and an emergency vehicle coming up behind."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import shapely
from shapely.geometry import LineString

from caad_sim import STEP_S
from caad_sim.core.vocab import AgentKind, AgentRole
from caad_sim.geometry.frames import wrap_angle
from caad_sim.policies.expert.context import ExpertMemory, RouteContext, time_to_cover
from caad_sim.policies.expert.prediction import LanePredictor

YIELDING_LINKS = ("minor", "stop", "allway_stop", "right_before_left")


def rule_stops(ctx: RouteContext, scene, s_ego: float, v: float, ego,
               memory: ExpertMemory) -> tuple[list[float], ExpertMemory]:
    """Route coordinates where the front bumper must stop now for lights, stop signs and full exits."""
    out = []
    stopped = memory.stopped_signs
    front = s_ego + 0.5 * ego.length
    for s_line, sl in ctx.stop_lines:
        if s_line < front - 0.5 or s_line > s_ego + 80.0:
            continue
        state = scene.signals.get(sl.id, "green")
        if sl.kind == "traffic_light":
            comfortable = v * v / (2.0 * ctx.cfg.right_of_way.light_decel) + 0.5
            if state == "red" or (state == "yellow" and s_line - front > comfortable):
                out.append(s_line)
        elif sl.id not in stopped:
            if v < 0.1 and s_line - front < 3.0:
                stopped = stopped | {sl.id}
            else:
                out.append(s_line)
    out += blocked_exits(ctx, scene, front, ego)
    return out, replace(memory, stopped_signs=stopped)


def blocked_exits(ctx: RouteContext, scene, front: float, ego) -> list[float]:
    """Don't block the box: wait before a junction whose exit has no room for us, rather than
    stop inside it across the paths of the cross traffic. A parked car in the exit is not a
    queue that will move up: we drive up to it and wait there (BlockedIntersection)."""
    r, a = ctx.route, scene.agents
    out = []
    for i, j, _ in ctx.junctions:
        entry, exit_ = float(r.s[i]), float(r.s[j])
        if front > entry - 0.5 or entry - front > 40.0:
            continue  # already in it, or far
        standing = (a.speed < 0.5) & (a.kind != AgentKind.PEDESTRIAN) & (a.role != AgentRole.PARKED)
        if not np.any(standing):
            continue
        s_a, lat = r.polyline.project(np.stack([a.x[standing], a.y[standing]], -1))
        room = s_a - 0.5 * a.length[standing] - exit_
        if np.any((np.abs(lat) < 1.5) & (room > -2.0) & (room < ego.length + 2.0)):
            out.append(entry - 0.5)
    return out


def give_way(ctx: RouteContext, predictor: LanePredictor, scene, s_ego: float, v: float, ego,
             memory: ExpertMemory) -> tuple[list[float], dict[str, float], ExpertMemory]:
    """A stop point at the entry of the next junction where we lack the right of way, while a
    foe that could not stop comfortably would reach our path before we have cleared it; and the
    foes that can still stop, with the metres they may drive (they are expected to give way once
    we are in the junction: SUMO's drivers, like Bench2Drive's flow actors, brake for a car
    already on it)."""
    r = ctx.route
    out, hold = [], {}
    committed = memory.committed
    front = s_ego + 0.5 * ego.length
    for n, (i0, i1, link) in enumerate(ctx.junctions):
        s_in, s_out = float(r.s[i0]), float(r.s[i1])
        if s_out < s_ego or s_in > s_ego + 60.0:
            continue
        prio = link.priority if link is not None else "major"
        if prio == "signal" and link is not None:
            state = scene.link_states.get(link.via[0] if link.via else "", "G")
            if state != "g":
                continue
        elif prio not in YIELDING_LINKS:
            continue
        blocking, yielding = foes(ctx, predictor, scene, i0, i1, s_out, s_ego, v, ego)
        if n in committed or front > s_in + 1.0:
            # On the junction: every foe that can still stop is expected to let us clear it.
            committed = committed | {n}
            hold.update(yielding)
        elif blocking:
            out.append(s_in - 0.5)
        else:
            hold.update(yielding)
    return out, hold, replace(memory, committed=committed)


def foes(ctx: RouteContext, predictor: LanePredictor, scene, i0: int, i1: int, s_out: float, s_ego: float, v: float,
         ego):
    """(a foe we must wait for?, {id: distance it can still drive} for the foes that can stop)."""
    r = ctx.route
    j1 = min(i1 + 6, len(r.points) - 1)
    corridor = LineString(r.points[max(i0 - 2, 0):j1 + 1]).buffer(2.4)
    shapely.prepare(corridor)
    a = scene.agents
    yielding: dict = {}
    if len(a) == 0:
        return False, yielding
    t_clear = time_to_cover(s_out + 6.0 - s_ego, v)
    ts = np.arange(0.0, ctx.cfg.right_of_way.yield_horizon + 1e-9, STEP_S)
    # drivers of a blind flow never give way: the gap plan (gaps.py) times our entry between them
    moving = (a.speed > 0.3) & (a.kind != AgentKind.PEDESTRIAN) & (a.role != AgentRole.PARKED) & (a.role != AgentRole.FLOW)
    near = np.hypot(a.x - ego.x, a.y - ego.y) < 90.0
    idx = np.flatnonzero(moving & near)
    if not len(idx):
        return False, yielding
    sub = a.select(idx)
    px, py, _ = predictor.predict(sub, ts)
    blocking = False
    for k in range(len(sub)):
        # traffic going our way on our path is a leader or a follower, not a foe
        j = int(np.argmin(np.hypot(r.points[:, 0] - sub.x[k], r.points[:, 1] - sub.y[k])))
        if np.hypot(*(r.points[j] - (sub.x[k], sub.y[k]))) < 2.0 and abs(float(wrap_angle(sub.yaw[k] - r.heading[j]))) < 0.5:
            continue
        inside = shapely.contains_xy(corridor, px[k], py[k])
        if not np.any(inside):
            continue
        k_in = int(np.argmax(inside))
        t_in = float(ts[k_in])
        if t_in > t_clear + ctx.cfg.right_of_way.yield_margin:
            continue
        after = np.flatnonzero(~inside[k_in:])
        t_out = float(ts[k_in + after[0]]) if len(after) else np.inf
        # when would our front reach the place where this foe crosses our path?
        s_cross, _ = r.polyline.project(np.array([px[k, k_in], py[k, k_in]]))
        t_arrive = time_to_cover(float(s_cross) - 2.0 - (s_ego + 0.5 * ego.length), v)
        if t_out + 0.5 < t_arrive:
            continue  # it will have crossed before we get there
        d_in = float(sub.speed[k]) * t_in
        if inside[0] or d_in < sub.speed[k] ** 2 / (2.0 * ctx.cfg.right_of_way.foe_comfort_decel) + ctx.cfg.right_of_way.foe_stop_buffer:
            blocking = True
        else:
            yielding[str(sub.ids[k])] = d_in - ctx.cfg.right_of_way.foe_stop_buffer
    return blocking, yielding


def emergency_behind(scene) -> bool:
    """An emergency vehicle with its lights on behind us, in our lane or the one we just left."""
    a, ego = scene.agents, scene.ego
    for k in np.flatnonzero(a.emergency_lights):
        dx, dy = a.x[k] - ego.x, a.y[k] - ego.y
        rx = dx * np.cos(ego.yaw) + dy * np.sin(ego.yaw)
        ry = -dx * np.sin(ego.yaw) + dy * np.cos(ego.yaw)
        if -70.0 < rx < 2.0 and abs(ry) < 3.0:
            return True
    return False
