"""No at-fault collision (NC) and time to collision (TTC), with nuPlan's at-fault rules: an axis-aligned
broad phase per chunk of steps before the exact separating-axis test of the boxes."""

from __future__ import annotations

import numpy as np

from caad_sim.geometry.boxes import boxes_overlap
from caad_sim.geometry.frames import wrap_angle
from caad_sim.metrics.pdms.base import SCAN_WINDOW, AgentFutures, Areas, EgoTrajectories, PDMParams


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
