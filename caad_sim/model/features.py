"""Observation fields (one sample or a batch) -> the normalised arrays the network reads.

One function serves the closed-loop policy (a batch of one) and training (columns read from the
collected Parquet files), so the model reads in closed loop exactly what it was trained on."""

from __future__ import annotations

import numpy as np

from caad_sim.core.errors import SpecError
from caad_sim.core.observation import AGENT_ATTRS, HISTORY_STEPS, LIGHT_STATES, STOP_KINDS, STOP_STATES
from caad_sim.core.types import AGENT_KINDS, COMMANDS, LANE_KINDS, LINK_PRIORITIES
from caad_sim.model.config import HISTORY_STRIDE, ModelConfig

# Normalisation constants: a checkpoint records them and the adapter refuses other values.
NORM = {"position_m": 50.0, "speed_mps": 15.0, "accel_mps2": 5.0, "length_m": 5.0, "width_m": 3.0}
OBS_FIELDS_V1 = ("ego_status", "command", "target_point", "route", "route_mask", "agents", "agents_mask",
                 "agents_kind", "map_polylines", "map_mask", "map_kind", "traffic_light", "stop_kind", "stop_distance")
OBS_FIELDS_V2 = ("agents_attr", "map_attr", "map_successors", "junctions", "junctions_mask", "route_priority",
                 "junction_distance")  # layout 2's own fields
OBS_FIELDS = OBS_FIELDS_V1 + OBS_FIELDS_V2
FRAMES = list(range(HISTORY_STEPS - 1, -1, -HISTORY_STRIDE))[::-1]  # oldest first, the present last
AGENT_FRAME_FEATURES = 8  # x, y, cos, sin, speed, length, width, valid
# The ego's own speed and the lane's speed limit, but not its accelerations, yaw rate or steering:
# those let an imitation model copy its own past motion (the "ego status" shortcut), and in
# closed loop such a copy runs away (docs/training.md).
EGO_FEATURES = 2 + len(COMMANDS) + 2 + len(LIGHT_STATES) + len(STOP_KINDS) + 2
PRIOR_POINTS = 10  # the route ahead at 2, 4, ... 20 m: the spatial path's prior
# Layout 2's inputs: the ego's next right of way (one-hot) and the distance to that junction
EGO_V2_FEATURES = len(LINK_PRIORITIES) + 2
AGENT_ATTR_FEATURES = len(AGENT_ATTRS)
MAP_ATTR_FEATURES = 3 + len(STOP_STATES) + len(LINK_PRIORITIES)  # in_junction, on_route, speed limit, two one-hots


def ego_features(observation: int) -> int:
    return EGO_FEATURES + (EGO_V2_FEATURES if observation == 2 else 0)


def observation_columns(obs) -> dict[str, np.ndarray]:
    """An Observation as a batch of one, field by field (layout 2's fields where it has them)."""
    return {f: np.asarray(v)[None] for f in OBS_FIELDS if (v := getattr(obs, f)) is not None}


def _one_hot(idx: np.ndarray, n: int) -> np.ndarray:
    out = np.zeros(idx.shape + (n,), dtype=np.float32)
    ok = (idx >= 0) & (idx < n)
    out[ok, idx[ok]] = 1.0
    return out


def model_inputs(cols: dict[str, np.ndarray], cfg: ModelConfig) -> dict[str, np.ndarray]:
    """Batched float32 inputs: ego (B, E), route (B, R*3), agents (B, A, H, F), agent_kind (B, A),
    agent_valid (B, A), map (B, P, Q, 3), map_kind (B, P), map_valid (B, P)."""
    P, S, L, W = NORM["position_m"], NORM["speed_mps"], NORM["length_m"], NORM["width_m"]
    st = np.asarray(cols["ego_status"], dtype=np.float32)
    stop_d = np.asarray(cols["stop_distance"], dtype=np.float32)
    ego = np.concatenate([
        np.clip(st[:, :1] / S, 0.0, 2.0), st[:, 5:6] / S,
        _one_hot(np.asarray(cols["command"]), len(COMMANDS)),
        np.clip(np.asarray(cols["target_point"], dtype=np.float32) / P, -4.0, 4.0),
        _one_hot(np.asarray(cols["traffic_light"]), len(LIGHT_STATES)),
        _one_hot(np.asarray(cols["stop_kind"]), len(STOP_KINDS)),
        np.where(stop_d >= 0, np.minimum(stop_d, 60.0) / P, 0.0)[:, None], (stop_d >= 0).astype(np.float32)[:, None],
    ], axis=1)
    rmask = np.asarray(cols["route_mask"], dtype=np.float32)
    route = np.concatenate([np.asarray(cols["route"], dtype=np.float32) / P, rmask[..., None]], -1).reshape(len(st), -1)
    prior = route_prior(np.asarray(cols["route"], dtype=np.float32), np.asarray(cols["route_mask"], dtype=bool))
    A = cfg.max_agents
    ag = np.asarray(cols["agents"], dtype=np.float32)[:, :A][:, :, FRAMES]
    am = np.asarray(cols["agents_mask"])[:, :A][:, :, FRAMES].astype(np.float32)
    scale = np.array([P, P, 1.0, 1.0, S, L, W], dtype=np.float32)
    agents = np.concatenate([ag / scale, am[..., None]], -1) * am[..., None]
    agent_kind = np.asarray(cols["agents_kind"])[:, :A]
    Pn = cfg.max_polylines
    mp = np.asarray(cols["map_polylines"], dtype=np.float32)[:, :Pn] / P
    mm = np.asarray(cols["map_mask"])[:, :Pn].astype(np.float32)
    map_kind = np.asarray(cols["map_kind"])[:, :Pn]
    out = {
        "ego": ego.astype(np.float32), "route": route.astype(np.float32), "route_prior": prior,
        "agents": agents.astype(np.float32), "agent_kind": np.maximum(agent_kind, 0).astype(np.int64),
        "agent_valid": am[:, :, -1] > 0, "map": np.concatenate([mp * mm[..., None], mm[..., None]], -1),
        "map_kind": np.maximum(map_kind, 0).astype(np.int64), "map_valid": (map_kind >= 0) & (mm.sum(-1) > 0),
    }
    if cfg.observation == 2:
        _layout2(cols, cfg, out)
    return out


def _layout2(cols: dict[str, np.ndarray], cfg: ModelConfig, out: dict[str, np.ndarray]) -> None:
    """Layout 2's inputs, added to `out`. An agent hidden now is read where it was last seen (a
    tracker coasting its track), so that its token, its forecast's origin and the collision
    re-score all start there; its `visible` attribute is 0."""
    missing = [f for f in OBS_FIELDS_V2 if f not in cols]
    if missing:
        raise SpecError("<observation>", missing[0], "an Observation of layout 2 (caad-obs-3), which this model reads; "
                        "collect the data again with this caad-sim")
    P, S = NORM["position_m"], NORM["speed_mps"]
    A, Pn = cfg.max_agents, cfg.max_polylines
    ag = out["agents"]  # (B, A, F, 8), the present last
    seen = ag[..., -1] > 0
    last = ag.shape[2] - 1 - np.argmax(seen[..., ::-1], axis=-1)  # the newest frame with the agent in it
    coast = ~seen[..., -1] & seen.any(-1)
    if coast.any():
        ag[..., -1, :][coast] = np.take_along_axis(ag, last[..., None, None], 2)[:, :, 0][coast]
    out["agent_valid"] = ag[:, :, -1, -1] > 0
    attr = np.asarray(cols["agents_attr"], dtype=np.float32)[:, :A].copy()
    attr[..., 0] = np.clip(attr[..., 0] / NORM["accel_mps2"], -2.0, 2.0)
    out["agent_attr"] = attr * out["agent_valid"][..., None]
    ma = np.asarray(cols["map_attr"], dtype=np.float32)[:, :Pn]
    out["map_attr"] = np.concatenate([ma[..., :2], ma[..., 2:3] / S, _one_hot(ma[..., 3].astype(np.int64), len(STOP_STATES)),
                                      _one_hot(ma[..., 4].astype(np.int64), len(LINK_PRIORITIES))], -1) \
        * out["map_valid"][..., None]
    jm = np.asarray(cols["junctions_mask"], dtype=bool)
    jp = np.asarray(cols["junctions"], dtype=np.float32) / P
    out["junctions"] = np.concatenate([jp * jm[..., None, None], np.broadcast_to(jm[..., None, None], jp.shape[:3] + (1,))],
                                      -1).astype(np.float32)
    out["junction_valid"] = jm
    jd = np.asarray(cols["junction_distance"], dtype=np.float32)
    out["ego"] = np.concatenate([out["ego"], _one_hot(np.asarray(cols["route_priority"]).astype(np.int64), len(LINK_PRIORITIES)),
                                 np.where(jd >= 0, jd / P, 0.0)[:, None], (jd >= 0).astype(np.float32)[:, None]],
                                1).astype(np.float32)


def route_prior(route: np.ndarray, mask: np.ndarray) -> np.ndarray:
    """(B, 10, 2) metres: the route points 2 ... 20 m ahead; past the route's end, its last
    segment continued (straight ahead where the route has fewer than two points)."""
    B = len(route)
    pts = np.concatenate([np.zeros((B, 1, 2), dtype=np.float32), route[:, 1:]], 1)  # point 0 is the ego's own
    ok = np.concatenate([np.ones((B, 1), dtype=bool), mask[:, 1:]], 1)
    n = ok.sum(1)  # valid points, the ego's included (route masks are a valid prefix)
    last = np.take_along_axis(pts, np.maximum(n - 1, 0)[:, None, None], 1)[:, 0]
    prev = np.take_along_axis(pts, np.maximum(n - 2, 0)[:, None, None], 1)[:, 0]
    d = last - prev
    norm = np.linalg.norm(d, axis=-1, keepdims=True)
    d = np.where(norm > 1e-3, d / np.maximum(norm, 1e-3), np.array([1.0, 0.0], dtype=np.float32))
    k = np.arange(1, PRIOR_POINTS + 1)
    extra = last[:, None] + (k[None, :, None] - (n[:, None, None] - 1)) * 2.0 * d[:, None]
    take = k[None, :] < n[:, None]
    return np.where(take[..., None], pts[:, np.minimum(k, pts.shape[1] - 1)], extra).astype(np.float32)


N_AGENT_KINDS, N_LANE_KINDS = len(AGENT_KINDS), len(LANE_KINDS)
