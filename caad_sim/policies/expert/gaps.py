"""Gap acceptance against drivers who will not yield: the blind actor flows (Bench2Drive's
ActorFlow and BicycleFlow drive at constant speed through anything until they hit it).

PDM-style rollouts of 4 s at a few constant target speeds cannot say "wait at the line, then
time a full-throttle start into the gap". This step can: it plans the ego's speed along its route
in the space-time plane of the blind drivers' forecasts (each on its lane at constant speed, which
is exact for these drivers):

- candidate speed profiles over `gaps.horizon` s (config.py): hold an acceleration a1 for tau seconds, then go at
  full throttle; plus "stop at the waiting line" (before the first place a blind driver crosses or
  joins our route);
- a profile is feasible if a blind driver that crosses or comes towards us keeps a margin from
  our box, box against box, with our box on the path our pure pursuit drives (driven_path); and if
  one going our way keeps its margin along the route (more behind us, where it closes at its own
  speed and will not brake);
- the most progress among the feasible profiles wins, but the last step's plan stands while it
  stays feasible and nothing gets much further; with none feasible (we are already in the
  stream), the one that keeps the largest margin.

The expert then takes the lower of this acceleration and its own (lights, stop signs, the other
traffic), and leaves the blind drivers it planned against out of the rest of its planning (a
blind leader included: the profiles keep the margin behind it too, at most at the flow's speed)."""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass

import numpy as np

from caad_sim.core.vocab import AgentKind, AgentRole
from caad_sim.geometry.boxes import box_clearance
from caad_sim.geometry.frames import wrap_angle
from caad_sim.policies.expert.context import RouteContext
from caad_sim.policies.expert.prediction import LanePredictor
from caad_sim.policies.expert.proposals import lookahead
from caad_sim.policies.idm import idm_accel_scalar
from caad_sim.vehicle.bicycle import BicycleParams

PROGRESS_AT = np.arange(1, 9) * 0.5  # s: the times of a plan's 4 s label (the expert's Plan.modes)
ACCEL_TAU = BicycleParams().accel_tau  # s: how fast the car's acceleration follows the command


@dataclass(frozen=True)
class GapPlan:
    accel: float  # the longitudinal command of the chosen profile (m/s^2)
    feasible: bool  # the chosen profile keeps every margin
    waiting: bool  # the chosen profile is the stop at the waiting line
    handled: frozenset[str]  # blind drivers this step planned against: left out of the rest of the planning
    progress: np.ndarray | None = None  # m the chosen profile travels by each of the label times (PROGRESS_AT)
    start: tuple[float, float] | None = None  # (acceleration held, scene time of its full-throttle start); None: waiting


def blind_gap(ctx: RouteContext, predictor: LanePredictor, scene, s_ego: float, v: float, ego,
              kept: tuple[float, float] | None = None) -> GapPlan | None:
    """The speed plan against the blind drivers near our route, or None when none comes onto it.
    `kept` is the last step's plan (GapPlan.start): its profile, continued, is a candidate again, so
    a plan to start into a gap in 1.3 s is not lost between the 0.5 s steps of the candidates'
    start times (creeping each step towards a start that never comes).

    Every other driver that crosses our route or comes towards us is planned against as a blind
    one too: a gap timed in the flow that a driver with the right of way then closes is lost at
    the last moment, with the ego braking hard past its waiting line (2084: a background car on
    the flow's road, which right_of_way.give_way first expects to yield and then, once the ego
    slows for the turn, expects to pass first)."""
    a, g = scene.agents, ctx.cfg.gaps
    near = np.hypot(a.x - ego.x, a.y - ego.y) < 150.0
    if not np.any(near & (a.role == AgentRole.FLOW)):
        return None
    # the other drivers: leaders (the gap must not need a start that a car ahead in our lane blocks) and crossers
    sub = a.select(near & ((a.role == AgentRole.FLOW) | ((a.kind != AgentKind.PEDESTRIAN) & (a.speed > 0.3))))
    is_blind = sub.role == AgentRole.FLOW
    ts = np.arange(0.0, g.horizon + 1e-9, g.dt)
    px, py, pyaw = predictor.predict(sub, ts)
    r = ctx.route
    s_k, lat = r.polyline.project(np.stack([px.ravel(), py.ravel()], -1))
    s_k, lat = s_k.reshape(px.shape), lat.reshape(px.shape)
    theta = wrap_angle(pyaw - np.interp(s_k, r.s, np.unwrap(r.heading)))
    along = np.abs(np.cos(theta)) * sub.length[:, None] / 2 + np.abs(np.sin(theta)) * sub.width[:, None] / 2
    across = np.abs(np.sin(theta)) * sub.length[:, None] / 2 + np.abs(np.cos(theta)) * sub.width[:, None] / 2
    on_route = (s_k > 0.5) & (s_k < r.s[-1] - 0.5) & (s_k > s_ego - 40.0)
    in_corr = on_route & (np.abs(lat) < 0.5 * ego.width + across + g.corridor_margin)
    if not np.any(in_corr):
        return None
    aligned = np.abs(theta) < g.aligned
    # the drivers planned against as ones who will not give way: the blind ones, and every other that
    # crosses or comes towards us (one going our way is a leader ahead or a follower, as before)
    firm = is_blind | ~aligned[:, 0]
    in_corr &= is_blind[:, None] | (aligned & (s_k > s_ego)) | (firm[:, None] & ~aligned)
    if not np.any(in_corr[is_blind]):
        return None
    handled = frozenset(str(i) for i, c in zip(sub.ids, in_corr.any(axis=1) & is_blind) if c)
    checked = in_corr
    v_flow = float(np.max(sub.speed[checked.any(axis=1) & is_blind]))
    front = s_ego + 0.5 * ego.length
    crossing = checked.any(axis=1) & firm
    line = waiting_line(ctx, front, ego.width, px[crossing], py[crossing], sub.length[crossing], sub.width[crossing])
    held = None if kept is None or kept[1] <= scene.time + 1e-9 else (kept[0], kept[1] - scene.time)
    key = (s_ego, v, float(ego.acc_lon), float(ego.length), line, v_flow, held)
    s_e, v_e, a_first, wait_index, phases = reused(ctx, "profiles", key,
                                                   lambda: _profiles(ctx, s_ego, v, ego, line, v_flow, ts, held))
    # the last step's plan, continued: a start now is every tau = 0 profile, a later one the held candidate
    keep = None if kept is None else (wait_index - 1 if held is not None else 0)
    # margins along the route, (P, A, T): negative where a profile comes too near a driver
    d = s_k[None] - s_e[:, None, :]
    need = 0.5 * ego.length + along[None] + np.where(
        aligned[None] & (d < 0.0), g.follower_margin + g.follower_headway * sub.speed[None, :, None], g.cross_margin)
    near = np.abs(d) - need
    # a blind driver that crosses or comes towards us: the two boxes themselves, ours where the
    # profile puts it on the path we drive. Along the route, a box that crosses at an angle counts
    # with its whole diagonal extent, and a left turn across a shallow oncoming lane found no gap
    # the flow leaves (1.6 s in its path where its cars leave 1.7 s). Every sample of them, not
    # only those in our corridor: a turn swings our box out of it (and
    # the PDM rollouts, which leave these drivers to this plan, would otherwise brake in their path)
    crossing = on_route & firm[:, None] & ~aligned
    crossing[~crossing.any(axis=1) | ~(checked.any(axis=1) | (np.abs(lat) < 8.0).any(axis=1))] = False
    checked = checked | crossing
    handled = handled | frozenset(str(i) for i, c in zip(sub.ids, crossing.any(axis=1)) if c)
    if np.any(crossing):
        ai, ti = np.nonzero(crossing)  # only the samples where a driver crosses are measured
        ex, ey, eh = driven_path(ctx, ego, s_ego, v_e[0], ts, s_e)  # (P, T) each
        clear = box_clearance(ex[:, ti], ey[:, ti], eh[:, ti], ego.length, ego.width,
                              px[ai, ti][None], py[ai, ti][None], pyaw[ai, ti][None],
                              sub.length[ai][None], sub.width[ai][None]) - g.box_margin
        clear[wait_index] += g.box_margin  # standing at the line, cars may pass close by: they do not come into us
        near[:, ai, ti] = clear
    near = np.where(checked[None], near, np.inf)  # (P, A, T)
    slack_blind, slack_other = near[:, firm].min(axis=(1, 2)), near[:, ~firm].min(axis=(1, 2), initial=np.inf)
    # a blind driver behind us in our lane at the horizon must not still be closing faster than we pull away
    behind = checked[:, -1] & aligned[:, -1] & is_blind
    if np.any(behind):
        gap = s_e[:, -1:] - s_k[None, behind, -1] - need[:, behind, -1]
        closing = np.maximum(sub.speed[None, behind] - v_e[:, -1:], 0.0)
        slack_blind = np.minimum(slack_blind, (gap - closing**2 / (2.0 * g.go_accel)).min(axis=1))
    # the most progress among the profiles that keep every margin; failing that, the blind drivers' margins
    # come first (the others brake for us), and with none kept, the profile that comes nearest to them
    def chosen(best: int, feasible: bool) -> GapPlan:
        a1, tau = phases[best]
        start = None if best == wait_index else (float(a1), scene.time + float(tau))
        return GapPlan(float(a_first[best]), feasible, best == wait_index, handled, _progress(s_e[best], s_ego, ts), start)

    for slack in (np.minimum(slack_blind, slack_other), slack_blind):
        ok = slack >= 0.0
        if keep is not None:  # the plan under way may use some of its margin (it is not driven to the centimetre)
            ok[keep] |= slack[keep] >= -g.keep_slack
        if np.any(ok):
            best = int(np.argmax(np.where(ok, s_e[:, -1], -np.inf)))
            # a plan that still keeps its margins is kept: switching each step between profiles of
            # about the same progress drives none of them, and the exact forecasts keep a plan valid
            if keep is not None and ok[keep] and s_e[best, -1] - s_e[keep, -1] < g.keep_gain:
                best = keep
            return chosen(best, bool(slack_other[best] >= 0.0))
    return chosen(int(np.argmax(slack_blind)), False)


def reused(ctx: RouteContext, name: str, key: tuple, compute):
    """compute(), or what it returned last time for the same key. The key holds every input that
    varies within an episode, so the value is the one compute() would give: a waiting ego (the
    same pose, speed and waiting line step after step) plans the same profiles and path again."""
    last = ctx.repeats.get(name)
    if last is not None and last[0] == key:
        return last[1]
    value = compute()
    ctx.repeats[name] = (key, value)
    return value


def driven_path(ctx: RouteContext, ego, s_ego: float, v_go: np.ndarray, ts: np.ndarray, s_at: np.ndarray):
    """Where the ego's box is when it has come to route coordinate s_at (any shape): on the path
    that its pure pursuit drives (the expert's own steering, proposals.py, with the bicycle
    model's steering rate) at the speeds v_go, from its pose now. Pursuit cuts a turn's corner,
    on a left turn by up to a metre towards the oncoming lane, so the route's centreline would
    place the box where it is not. Scalar arithmetic: this runs every step a blind flow is near."""
    r = ctx.route
    p = BicycleParams()
    # the route as Python floats for the scalar loop: the same every step of the episode
    rs, rx, ry, rh = reused(ctx, "route_floats", (), lambda: (r.s.tolist(), r.points[:, 0].tolist(),
                                                               r.points[:, 1].tolist(), np.unwrap(r.heading).tolist()))
    _, offset = r.polyline.project(np.array([ego.x, ego.y]))
    offset = float(offset)

    def at(u: float):  # the segment of route coordinate u, and how far along it
        j = min(max(bisect.bisect_right(rs, u) - 1, 0), len(rs) - 2)
        return j, min(max((u - rs[j]) / max(rs[j + 1] - rs[j], 1e-9), 0.0), 1.0)

    def on_route(u: float):  # the point at route coordinate u, at our offset, and the heading there
        j, t = at(u)
        h = rh[j] + t * (rh[j + 1] - rh[j])
        return rx[j] + t * (rx[j + 1] - rx[j]) - offset * math.sin(h), ry[j] + t * (ry[j + 1] - ry[j]) + offset * math.cos(h), h

    def heading(u: float):
        j, t = at(u)
        return rh[j] + t * (rh[j + 1] - rh[j])

    x, y, yaw, steer = float(ego.x), float(ego.y), float(ego.yaw), float(ego.steer)
    out = reused(ctx, "driven_path", (x, y, yaw, steer, s_ego, v_go.tobytes()),
                 lambda: _pursuit(x, y, yaw, steer, s_ego, v_go, ts, on_route, heading, p))
    xs, ys, yaws, u = out.T
    # past the simulated stretch: the route at the offset
    u_at = np.maximum(s_at, u[0])
    inside = u_at <= u[-1]
    rxy, rhd = r.polyline.interpolate(u_at)
    px = np.where(inside, np.interp(u_at, u, xs), rxy[..., 0] - offset * np.sin(rhd))
    py = np.where(inside, np.interp(u_at, u, ys), rxy[..., 1] + offset * np.cos(rhd))
    return px, py, np.where(inside, np.interp(u_at, u, yaws), rhd)


def _pursuit(x: float, y: float, yaw: float, steer: float, u_k: float, v_go, ts, on_route, heading, p: BicycleParams):
    """(T, 4): x, y, yaw and route coordinate of the pursuit at the speeds v_go, from the pose given."""
    dt, rate = float(ts[1] - ts[0]), p.max_steer_rate * float(ts[1] - ts[0])
    out = np.zeros((len(ts), 4))
    for k, v in enumerate(v_go.tolist()):
        out[k] = x, y, yaw, u_k
        ax, ay, _ = on_route(u_k + float(lookahead(v)))
        alpha = (math.atan2(ay - y, ax - x) - yaw + math.pi) % (2 * math.pi) - math.pi
        cmd = math.atan(2.0 * p.wheelbase * math.sin(alpha) / max(math.hypot(ax - x, ay - y), 1.0))
        cmd = min(max(cmd, -p.max_steer), p.max_steer)
        steer += min(max(cmd - steer, -rate), rate)
        beta = math.atan(0.5 * math.tan(steer))
        yaw_rate = v * math.cos(beta) * math.tan(steer) / p.wheelbase
        yaw_mid = yaw + 0.5 * yaw_rate * dt
        x, y, yaw = x + v * math.cos(yaw_mid + beta) * dt, y + v * math.sin(yaw_mid + beta) * dt, yaw + yaw_rate * dt
        u_k += v * dt * math.cos(yaw - heading(u_k))
    return out


def _progress(s_profile: np.ndarray, s_ego: float, ts: np.ndarray) -> np.ndarray:
    return np.interp(PROGRESS_AT, ts, s_profile) - s_ego


def waiting_line(ctx: RouteContext, front: float, ego_width: float, px, py, length, width) -> float:
    """Route s where our front bumper waits: the margins short of the first route point ahead that
    a blind driver's forecast path comes onto (our corridor). Measured on the paths as lines, not
    on their samples in time, so that it stands still while car after car of a flow goes by."""
    r, g = ctx.route, ctx.cfg.gaps
    ahead = np.flatnonzero((r.s > front) & (r.s < front + g.line_lookahead))
    if not len(ahead) or px.shape[1] < 2:
        return np.inf
    # only the route points within reach of a driver's path, and only the drivers within reach of
    # one of them: the box round a path, widened by the most any corridor can reach, holds every hit
    reach = 0.5 * ego_width + 0.5 * np.hypot(length, width) + g.corridor_margin + 1e-6  # (A,)
    pts = r.points[ahead]
    gx = np.maximum(np.maximum(px.min(axis=1)[None] - pts[:, :1], pts[:, :1] - px.max(axis=1)[None]), 0.0)
    gy = np.maximum(np.maximum(py.min(axis=1)[None] - pts[:, 1:], pts[:, 1:] - py.max(axis=1)[None]), 0.0)
    near = gx * gx + gy * gy <= reach[None] ** 2  # (M, A)
    rows, cols = np.flatnonzero(near.any(axis=1)), np.flatnonzero(near.any(axis=0))
    if not len(rows):
        return np.inf
    ahead, px, py, length, width = ahead[rows], px[cols], py[cols], length[cols], width[cols]
    pts, heading = r.points[ahead], r.heading[ahead]
    a = np.stack([px[:, :-1], py[:, :-1]], -1)  # (A, T-1, 2) segment starts
    d = np.stack([px[:, 1:], py[:, 1:]], -1) - a
    rel = pts[:, None, None, :] - a[None]  # (M, A, T-1, 2)
    t = np.clip(np.einsum("makj,akj->mak", rel, d) / np.maximum(np.einsum("akj,akj->ak", d, d), 1e-9), 0.0, 1.0)
    dist = np.linalg.norm(rel - t[..., None] * d[None], axis=-1)
    theta = wrap_angle(np.arctan2(d[..., 1], d[..., 0])[None] - heading[:, None, None])
    across = np.abs(np.sin(theta)) * length[None, :, None] / 2 + np.abs(np.cos(theta)) * width[None, :, None] / 2
    along = np.abs(np.cos(theta)) * length[None, :, None] / 2 + np.abs(np.sin(theta)) * width[None, :, None] / 2
    hit = dist < 0.5 * ego_width + across + g.corridor_margin
    first = np.flatnonzero(hit.any(axis=(1, 2)))
    if not len(first):
        return np.inf
    m = first[0]
    return float(r.s[ahead[m]] - along[m][hit[m]].max()) - g.cross_margin - g.wait_buffer


def _profiles(ctx: RouteContext, s_ego: float, v: float, ego, line: float, v_flow: float, ts, held=None):
    """(s (P, T), v (P, T), first acceleration (P,), index of the waiting profile, (a1, tau) of each)
    of the candidates: every (a1, tau) pair, the last step's `held` (a1, tau) continued, then "stop
    at the waiting line" (IDM towards a car standing there)."""
    r, g = ctx.route, ctx.cfg.gaps
    assert ctx.gap_speeds is not None  # route_context fills it
    v_limit = np.minimum(ctx.gap_speeds, max(v_flow, 2.0))  # the speeds it drives at through a gap, at most the flow's
    accels, times = np.array(g.phase_accels), np.array(g.phase_times)
    a1, tau = np.repeat(accels, len(times)), np.tile(times, len(accels))
    if held is not None:
        a1, tau = np.append(a1, held[0]), np.append(tau, held[1])
    a1, tau = np.append(a1, 0.0), np.append(tau, 0.0)
    P, T = len(a1), len(ts)
    s, vel = np.full(P, s_ego), np.full(P, max(v, 0.0))
    s_out, v_out, acc0 = np.zeros((P, T)), np.zeros((P, T)), np.zeros(P)
    # the car's acceleration follows the command through its actuator lag (vehicle/bicycle.py): a
    # plan that assumed full throttle at once would find itself short of the gap, and brake in it
    actual = np.full(P, float(ego.acc_lon))
    follow = 1.0 - np.exp(-g.dt / ACCEL_TAU)
    commands = np.where(ts[:, None] < tau[None] - 1e-9, a1[None], g.go_accel)  # (T, P): hold a1, then full throttle
    wait_idm = g.wait_idm.params()
    for k in range(T):
        s_out[:, k], v_out[:, k] = s, vel
        cap = np.interp(s, r.s, v_limit)
        acc = commands[k]
        room = line - float(s[-1]) - 0.5 * ego.length
        # at the line, stand: IDM's floor on the gap would let us creep on into their path
        w = float(vel[-1])
        acc[-1] = idm_accel_scalar(w, float(cap[-1]), room, w, wait_idm) if room > wait_idm.min_gap else -8.0
        actual = actual + follow * (acc - actual)
        new = np.clip(vel + actual * g.dt, 0.0, np.maximum(cap, vel - 8.0 * g.dt))
        actual = np.where((new <= 0.0) & (actual < 0.0), 0.0, actual)  # a stopped car does not roll back
        if k == 0:  # what the profile does at once, the speed cap and standstill included
            acc0 = np.where(vel + acc * g.dt > cap, np.minimum(acc, (cap - vel) / g.dt), np.maximum(acc, -vel / g.dt))
        vel = new
        s = s + vel * g.dt
    return s_out, v_out, acc0, P - 1, np.stack([a1, tau], -1)
