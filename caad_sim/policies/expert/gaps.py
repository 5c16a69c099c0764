"""Gap acceptance against drivers who will not yield: the blind actor flows (Bench2Drive's
ActorFlow and BicycleFlow drive at constant speed through anything until they hit it).

PDM-style rollouts of 4 s at a few constant target speeds cannot say "wait at the line, then
time a full-throttle start into the gap". This step can: it plans the ego's speed along its route
in the space-time plane of the blind drivers' forecasts (each on its lane at constant speed, which
is exact for these drivers):

- candidate speed profiles over GAP_HORIZON s: hold an acceleration a1 for tau seconds, then go at
  full throttle; plus "stop at the waiting line" (before the first place a blind driver crosses or
  joins our route);
- a profile is feasible if, whenever a blind driver is in our corridor, its distance along the
  route from us keeps a margin (more behind us, where it closes at its own speed and will not brake);
- the most progress among the feasible profiles wins; with none feasible (we are already in the
  stream), the one that keeps the largest margin.

The expert then takes the lower of this acceleration and its own (lights, stop signs, the other
traffic), and leaves the blind drivers it planned against out of the rest of its planning (a
blind leader included: the profiles keep the margin behind it too, at most at the flow's speed)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from caad_sim.geometry.frames import wrap_angle
from caad_sim.policies.expert.context import RouteContext
from caad_sim.policies.idm import IDMParams, idm_accel

GAP_HORIZON = 10.0  # s: long enough to be past a junction, or up to the flow's speed after a merge
GAP_DT = 0.2  # s
GO_ACCEL = 3.0  # m/s^2: full throttle (the bicycle model's limit)
PHASE_ACCELS = np.array([-4.0, -3.0, -2.0, -1.0, 0.0, 1.0, 2.0])  # m/s^2 held before the start
PHASE_TIMES = np.arange(0.0, 3.01, 0.5)  # s they are held for: a later start is into a gap not yet seen
CORRIDOR_MARGIN = 0.3  # m beside our box within which a driver is on our path
CROSS_MARGIN = 0.75  # m kept along the route from a driver crossing or joining ahead of us
FOLLOWER_MARGIN = 2.0  # m kept ahead of a driver behind us in our lane ...
FOLLOWER_HEADWAY = 0.4  # ... plus this many seconds of its speed
ALIGNED = 0.6  # rad between a driver's heading and the route's: it goes our way
WAIT_BUFFER = 0.5  # m more than the margin, where we wait
WAIT_IDM = IDMParams(min_gap=0.3, headway=0.5, accel=2.0, decel=3.5)  # the approach to the waiting line


@dataclass(frozen=True)
class GapPlan:
    accel: float  # the longitudinal command of the chosen profile (m/s^2)
    feasible: bool  # some profile keeps every margin
    waiting: bool  # the chosen profile is the stop at the waiting line
    handled: frozenset[str]  # blind drivers this step planned against: left out of the rest of the planning


def blind_gap(ctx: RouteContext, scene, s_ego: float, v: float, ego) -> GapPlan | None:
    """The speed plan against the blind drivers near our route, or None when none comes onto it."""
    a = scene.agents
    blind = np.flatnonzero((a.role == "flow") & (np.hypot(a.x - ego.x, a.y - ego.y) < 150.0))
    if not len(blind):
        return None
    sub = a.select(blind)
    ts = np.arange(0.0, GAP_HORIZON + 1e-9, GAP_DT)
    px, py, pyaw = ctx.predictor.predict(sub, ts)
    r = ctx.route
    s_k, lat = r.polyline.project(np.stack([px.ravel(), py.ravel()], -1))
    s_k, lat = s_k.reshape(px.shape), lat.reshape(px.shape)
    theta = wrap_angle(pyaw - np.interp(s_k, r.s, np.unwrap(r.heading)))
    along = np.abs(np.cos(theta)) * sub.length[:, None] / 2 + np.abs(np.sin(theta)) * sub.width[:, None] / 2
    across = np.abs(np.sin(theta)) * sub.length[:, None] / 2 + np.abs(np.cos(theta)) * sub.width[:, None] / 2
    on_route = (s_k > 0.5) & (s_k < r.s[-1] - 0.5) & (s_k > s_ego - 40.0)
    in_corr = on_route & (np.abs(lat) < 0.5 * ego.width + across + CORRIDOR_MARGIN)
    if not np.any(in_corr):
        return None
    aligned = np.abs(theta) < ALIGNED
    handled = frozenset(str(i) for i, c in zip(sub.ids, in_corr.any(axis=1)) if c)
    checked = in_corr
    v_flow = float(np.max(sub.speed[checked.any(axis=1)]))
    s_e, v_e, a_first, wait_index = _profiles(ctx, s_ego, v, ego, s_k, along, checked, v_flow, ts)
    # margins along the route, (P, A, T): negative where a profile comes too near a driver
    d = s_k[None] - s_e[:, None, :]
    need = 0.5 * ego.length + along[None] + np.where(
        aligned[None] & (d < 0.0), FOLLOWER_MARGIN + FOLLOWER_HEADWAY * sub.speed[None, :, None], CROSS_MARGIN)
    slack = np.where(checked[None], np.abs(d) - need, np.inf).min(axis=(1, 2))
    # a driver behind us in our lane at the horizon must not still be closing faster than we can pull away
    behind = checked[:, -1] & aligned[:, -1]
    if np.any(behind):
        gap = s_e[:, -1:] - s_k[None, behind, -1] - need[:, behind, -1]
        closing = np.maximum(sub.speed[None, behind] - v_e[:, -1:], 0.0)
        slack = np.minimum(slack, (gap - closing**2 / (2.0 * GO_ACCEL)).min(axis=1))
    feasible = slack >= 0.0
    global LAST_SLACK
    LAST_SLACK = (float(slack[:-1].max()), float(slack[-1]))
    if np.any(feasible):
        progress = np.where(feasible, s_e[:, -1], -np.inf)
        best = int(np.argmax(progress))
    else:
        best = int(np.argmax(slack))
    return GapPlan(float(a_first[best]), bool(feasible[best]), best == wait_index, handled)


def _profiles(ctx: RouteContext, s_ego: float, v: float, ego, s_k, along, checked, v_flow: float, ts):
    """(s (P, T), v (P, T), first acceleration (P,), index of the waiting profile) of the candidates:
    every (a1, tau) pair, then "stop at the waiting line" (IDM towards a car standing there)."""
    r = ctx.route
    v_limit = np.minimum(ctx.target_speeds, max(v_flow, 2.0))  # the speeds the expert will drive at, at most the flow's
    a1 = np.append(np.repeat(PHASE_ACCELS, len(PHASE_TIMES)), 0.0)
    tau = np.append(np.tile(PHASE_TIMES, len(PHASE_ACCELS)), 0.0)
    ahead = checked & (s_k - along > s_ego + 0.5 * ego.length)
    # where our front bumper stops to wait: the margin short of the first place a driver comes onto our path
    line = float(np.min((s_k - along)[ahead])) - CROSS_MARGIN - WAIT_BUFFER if np.any(ahead) else np.inf
    P, T = len(a1), len(ts)
    s, vel = np.full(P, s_ego), np.full(P, max(v, 0.0))
    s_out, v_out, acc0 = np.zeros((P, T)), np.zeros((P, T)), np.zeros(P)
    for k, t in enumerate(ts):
        s_out[:, k], v_out[:, k] = s, vel
        cap = np.interp(s, r.s, v_limit)
        acc = np.where(t < tau - 1e-9, a1, GO_ACCEL)
        room = line - s[-1] - 0.5 * ego.length
        acc[-1] = float(idm_accel(vel[-1], cap[-1], room, vel[-1], WAIT_IDM)) if room > -0.5 else -8.0
        new = np.clip(vel + acc * GAP_DT, 0.0, np.maximum(cap, vel - 8.0 * GAP_DT))
        if k == 0:
            acc0 = (new - vel) / GAP_DT  # what the profile does, the speed cap included
        vel = new
        s = s + vel * GAP_DT
    return s_out, v_out, acc0, P - 1
