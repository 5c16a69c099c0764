"""Candidate paths around the route and their closed-loop rollout (IDM along the path, pure
pursuit for steering, the bicycle model for motion), batched over proposals."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from caad_sim import STEP_S
from caad_sim.geometry.polyline import project
from caad_sim.policies.idm import IDMParams, idm_accel
from caad_sim.vehicle.bicycle import BicycleModel, BicycleState

HORIZON_STEPS = 40  # 4 s at 0.1 s, as PDM-Closed
DT = STEP_S


@dataclass
class PathSet:
    """K paths sampled on one grid of route arc length: points (K, N, 2), lateral offsets (K, N)."""

    s: np.ndarray  # (N,)
    points: np.ndarray  # (K, N, 2)
    offsets: np.ndarray  # (K, N)
    targets: np.ndarray  # (K,) final lateral offset of each path


def lookahead(v):
    """Pure pursuit's lookahead (m) at speed v (m/s): where the expert's steering aims."""
    return np.minimum(np.maximum(0.8 * v + 4.0, 4.0), 25.0)


def smoothstep(x):
    x = np.clip(x, 0.0, 1.0)
    return x * x * (3.0 - 2.0 * x)


def build_paths(ref_xy, ref_heading, s_grid, s_ego, d_ego, targets, speed) -> PathSet:
    """Paths that blend from the ego's current lateral offset to each target offset."""
    targets = np.asarray(targets, dtype=float)
    normal = np.stack([-np.sin(ref_heading), np.cos(ref_heading)], axis=-1)  # (N, 2)
    blend_len = np.where(np.abs(targets - d_ego) > 2.0, np.clip(2.5 * speed, 9.0, 35.0), np.clip(1.5 * speed, 6.0, 20.0))
    w = smoothstep((s_grid[None, :] - s_ego) / blend_len[:, None])  # (K, N)
    offsets = d_ego + (targets[:, None] - d_ego) * w
    points = ref_xy[None] + offsets[..., None] * normal[None]
    return PathSet(s_grid, points, offsets, targets)


def _interp_path(paths: PathSet, k: np.ndarray, u: np.ndarray) -> np.ndarray:
    """Points of path k[i] at route coordinate u[i]."""
    s = paths.s
    j = np.minimum(np.maximum(np.searchsorted(s, u) - 1, 0), len(s) - 2)
    t = np.minimum(np.maximum((u - s[j]) / (s[j + 1] - s[j]), 0.0), 1.0)[:, None]
    return paths.points[k, j] * (1 - t) + paths.points[k, j + 1] * t


@dataclass
class Rollout:
    x: np.ndarray  # (P, T+1)
    y: np.ndarray
    yaw: np.ndarray
    v: np.ndarray
    accel: np.ndarray  # (P, T+1) realised
    u: np.ndarray  # (P, T+1) route coordinate
    first_accel_cmd: np.ndarray  # (P,)
    first_steer_cmd: np.ndarray  # (P,)


def rollout(model: BicycleModel, state0: BicycleState, paths: PathSet, path_of: np.ndarray, v0: np.ndarray,
            ref_xy, agents_u, agents_lat, agents_v, agents_len, agents_wid, obstacles_u, ego_len, ego_wid,
            idm: IDMParams, agents_extra_gap=None) -> Rollout:
    """Closed-loop unroll of P proposals. agents_* are (A, T+1) route-coordinate predictions;
    obstacles_u (P, O) virtual stop points (route coordinate of where the front bumper must stop)."""
    P = len(path_of)
    st = BicycleState(*(np.full(P, float(getattr(state0, f))) for f in ("x", "y", "yaw", "speed", "steer", "accel")))
    T = HORIZON_STEPS
    out = {k: np.zeros((P, T + 1)) for k in ("x", "y", "yaw", "v", "accel", "u")}
    u, _ = project(ref_xy, paths.s, np.stack([st.x, st.y], -1))
    ref_heading = np.unwrap(np.arctan2(np.gradient(ref_xy[:, 1]), np.gradient(ref_xy[:, 0])))
    first_a: np.ndarray | None = None
    first_s: np.ndarray | None = None
    L = model.params.wheelbase
    A = agents_u.shape[0]
    if A:
        # each path's lateral offset where each agent is predicted, for all times at once: (P, A, T+1)
        off = np.stack([np.interp(agents_u.ravel(), paths.s, paths.offsets[k]).reshape(agents_u.shape)
                        for k in range(paths.offsets.shape[0])])[path_of]
        in_corr = np.abs(agents_lat[None] - off) < 0.5 * (ego_wid + agents_wid[None, :, None]) + 0.3
        half_len = 0.5 * (agents_len[None, :] + ego_len)
        if agents_extra_gap is not None:  # keep room to steer round things that will not move
            half_len = half_len + agents_extra_gap[None, :]
    rows = np.arange(P)
    for t in range(T + 1):
        out["x"][:, t], out["y"][:, t], out["yaw"][:, t] = st.x, st.y, st.yaw
        out["v"][:, t], out["accel"][:, t], out["u"][:, t] = st.speed, st.accel, u
        if t == T:
            break
        gap = np.full(P, np.inf)
        lead_v = np.zeros(P)
        if A:
            au = agents_u[:, t]
            g = au[None] - u[:, None] - half_len
            g = np.where(in_corr[:, :, t] & (au[None] > u[:, None]), g, np.inf)
            j = np.argmin(g, axis=1)
            gap = g[rows, j]
            lead_v = np.where(np.isfinite(gap), agents_v[j, t], 0.0)
        if obstacles_u.shape[1]:
            og = obstacles_u - (u[:, None] + 0.5 * ego_len)
            og = np.where(og > -0.5 * ego_len, og, np.inf)
            ogm = og.min(axis=1)
            take = ogm < gap
            gap = np.where(take, np.maximum(ogm, 0.0), gap)
            lead_v = np.where(take, 0.0, lead_v)
        a_cmd = idm_accel(st.speed, v0, gap, st.speed - lead_v, idm)
        # pure pursuit on the path
        aim = _interp_path(paths, path_of, u + lookahead(st.speed))
        dx, dy = aim[:, 0] - st.x, aim[:, 1] - st.y
        alpha = np.arctan2(dy, dx) - st.yaw
        alpha = (alpha + np.pi) % (2 * np.pi) - np.pi
        steer = np.arctan(2.0 * L * np.sin(alpha) / np.maximum(np.hypot(dx, dy), 1.0))
        if t == 0:
            first_a, first_s = a_cmd.copy(), steer.copy()
        st = model.step(st, a_cmd, steer, DT)
        # progress along the reference: the travelled distance projected on its direction there
        u = u + st.speed * DT * np.cos(st.yaw - np.interp(u, paths.s, ref_heading))
    assert first_a is not None and first_s is not None  # horizon >= 1 step
    return Rollout(out["x"], out["y"], out["yaw"], out["v"], out["accel"], out["u"], first_a, first_s)
