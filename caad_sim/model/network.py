"""The CaAD reference planner: a small query-based scene encoder/decoder in the style of HiP-AD's
unified decoder, with perception replaced by the ground-truth Observation (objects as tokens, as
PlanT does), plus CaAD's ego-centric joint-causal module.

    agents (history) --temporal attention--> agent tokens --\
    map polylines ------point MLP, max-pool-> map tokens -----+--> scene encoder (agent-agent and
    route, ego status ------------------------> ego/route ---/     interaction attention)
    joint module: per entity a (1+M) stack [x; z_1..z_M], Agent-Mode Attention along the stack,
                  then attention across entities within each scene mode; the first token of each
                  stack updates the entity's embedding
    heads: multi-granularity ego plans (temporal + spatial, modes, scores) from planning queries;
           K marginal modes per agent; the joint refinement head decodes, per scene mode, the ego's
           Gaussian trajectory (mu, sigma), its path and the agents' trajectories.
"""

from __future__ import annotations

import torch
from torch import nn

from caad_sim import EGO_LENGTH, EGO_WIDTH
from caad_sim.core.observation import ROUTE_POINTS
from caad_sim.model.config import FUTURE_STEPS, PATH_POINTS, PLAN_STEPS, ModelConfig
from caad_sim.model.features import (
    AGENT_ATTR_FEATURES,
    AGENT_FRAME_FEATURES,
    FRAMES,
    MAP_ATTR_FEATURES,
    N_AGENT_KINDS,
    N_LANE_KINDS,
    NORM,
    ego_features,
)

POS_SCALE = 10.0  # m per unit of a head's output
LOG_SIGMA = (-3.0, 3.0)  # clamp of the ego head's log sigma (metres), joint_loss "wta-nll"
SIGMA_FLOOR = 0.05  # m: the joint head's sigma is softplus + this floor, so the NLL's 1/sigma^2 stays bounded
PLAN_DT = 0.5  # s between temporal waypoints
FULL_BRAKE = 6.0  # m/s^2: the speed anchors always hold a stop at this deceleration, from any speed
COLLISION_RADIUS = 2.0  # m between centres at one time: a mode meeting an agent's forecast
BEHIND_M = -1.0  # agents whose centre is this far behind the ego's are not the ego's to avoid


ANCHOR_RESIDUAL = 2.0  # m per unit of the progress head's output, around its mode's anchor


def progress_of(traj: torch.Tensor) -> torch.Tensor:
    """Distance travelled (..., T) along a trajectory (..., T, 2) that starts at the ego."""
    pts = torch.cat([torch.zeros_like(traj[..., :1, :]), traj], -2)
    return torch.cumsum(torch.linalg.vector_norm(pts[..., 1:, :] - pts[..., :-1, :], dim=-1), -1)


def along_path(spatial: torch.Tensor, progress: torch.Tensor) -> torch.Tensor:
    """Points at distances `progress` (..., T) along the path from the ego through `spatial`
    (..., P, 2); past its end the last segment goes on. Differentiable in both."""
    path = torch.cat([torch.zeros_like(spatial[..., :1, :]), spatial], -2)
    seg = path[..., 1:, :] - path[..., :-1, :]
    length = torch.linalg.vector_norm(seg, dim=-1).clamp(min=1e-3)
    cum = torch.cumsum(length, -1)
    # the segment of each point: the number of segment ends before it (searchsorted, which ONNX lacks)
    idx = (cum[..., None, :-1] < progress[..., None]).sum(-1)
    start = torch.gather(cum - length, -1, idx)
    t = (progress - start) / torch.gather(length, -1, idx)
    i2 = idx[..., None].expand(*idx.shape, 2)
    return torch.gather(path[..., :-1, :], -2, i2) + t[..., None] * torch.gather(seg, -2, i2)


def anchor_progress(accel: torch.Tensor, speed: torch.Tensor) -> torch.Tensor:
    """Speed anchors (M, T) of accelerations (m/s^2 over each 0.5 s) from the ego's speed (B,):
    the distance travelled at each 0.5 s (B, M, T); a speed that would fall below 0 stays 0."""
    v, d, out = speed[:, None].expand(-1, accel.shape[0]), torch.zeros_like(accel[None, :, 0]), []
    for k in range(accel.shape[-1]):
        v = (v + accel[None, :, k] * PLAN_DT).clamp(min=0.0)
        d = d + v * PLAN_DT
        out.append(d)
    return torch.stack(out, -1)


def _ego_plan(raw: torch.Tensor, prior: torch.Tensor, anchors: torch.Tensor):
    """A plan head's raw output (B, M, PLAN_OUT) -> (temporal, spatial). The spatial path is the
    route ahead plus a residual. The temporal waypoints lie along that path, at the progress of
    the mode's speed-profile anchor (k-means of the expert's, as HiP-AD's anchors) plus a residual,
    and then a small 2-D residual: HiP-AD's two granularities, kept consistent with each other."""
    B, M = raw.shape[:2]
    T2, S2 = PLAN_STEPS * 2, PATH_POINTS * 2
    spatial = prior[:, None] + raw[..., :S2].reshape(B, M, PATH_POINTS, 2) * POS_SCALE
    progress = (anchors + raw[..., S2 : S2 + PLAN_STEPS] * ANCHOR_RESIDUAL).clamp(min=0.0)  # anchors (B, M, T)
    residual = raw[..., S2 + PLAN_STEPS : S2 + PLAN_STEPS + T2].reshape(B, M, PLAN_STEPS, 2)
    return along_path(spatial, progress) + residual, spatial


PLAN_OUT = PATH_POINTS * 2 + PLAN_STEPS * 3  # spatial residual, progress increments, temporal residual


def _mlp(n_in: int, n_out: int, hidden: int) -> nn.Sequential:
    return nn.Sequential(nn.Linear(n_in, hidden), nn.ReLU(), nn.Linear(hidden, n_out))


def _layer(d: int, heads: int) -> nn.TransformerEncoderLayer:
    return nn.TransformerEncoderLayer(d, heads, 2 * d, dropout=0.0, batch_first=True, norm_first=True)


class CaADPlanner(nn.Module):
    plan_anchors: torch.Tensor  # buffers (register_buffer): saved with the weights
    joint_anchors: torch.Tensor

    def __init__(self, cfg: ModelConfig):
        super().__init__()
        self.cfg = cfg
        d, h = cfg.d_model, cfg.heads
        self.agent_in = _mlp(AGENT_FRAME_FEATURES, d, d)
        self.frame_pos = nn.Parameter(torch.zeros(len(FRAMES), d))
        self.temporal_attn = _layer(d, h)
        self.agent_kind = nn.Embedding(N_AGENT_KINDS, d)
        self.map_point = _mlp(3, d, d)
        self.map_kind = nn.Embedding(N_LANE_KINDS, d)
        self.route_in = _mlp(ROUTE_POINTS * 3, d, 2 * d)
        self.ego_in = _mlp(ego_features(cfg.observation), d, 2 * d)
        self.token_type = nn.Embedding(5 if cfg.observation == 2 else 4, d)  # ego, route, agent, map (, junction)
        if cfg.observation == 2:  # layout 2: attributes added to the agent and lane tokens; junction outline tokens
            self.agent_attr = nn.Linear(AGENT_ATTR_FEATURES, d)
            self.map_attr = nn.Linear(MAP_ATTR_FEATURES, d)
        self.encoder = nn.TransformerEncoder(_layer(d, h), cfg.encoder_layers, enable_nested_tensor=False)
        # speed-profile anchors, fitted to the training data and saved with the weights: accelerations
        # over each 0.5 s applied to the ego's speed (anchors "speed"), or metres travelled (format 1)
        self.register_buffer("plan_anchors", torch.zeros(cfg.ego_modes, PLAN_STEPS))
        self.register_buffer("joint_anchors", torch.zeros(cfg.joint_modes if cfg.joint else 1, PLAN_STEPS))
        self.anchor_in = _mlp(PLAN_STEPS, d, d)
        self.plan_queries = nn.Parameter(torch.randn(cfg.ego_modes, d) * 0.02)
        self.plan_decoder = nn.TransformerDecoderLayer(d, h, 2 * d, dropout=0.0, batch_first=True, norm_first=True)
        self.plan_head = _mlp(d, PLAN_OUT + 1, 2 * d)
        self.agent_head = _mlp(d, cfg.agent_modes * (FUTURE_STEPS * 2 + 1), 2 * d)
        if cfg.joint:
            self.ego_joint_modes = nn.Parameter(torch.randn(cfg.joint_modes, d) * 0.02)
            self.agent_joint_modes = nn.Parameter(torch.randn(cfg.joint_modes, d) * 0.02)
            self.agent_mode_attn = _layer(d, h)
            self.scene_mode_attn = _layer(d, h)
            self.joint_ego_head = _mlp(d, PLAN_OUT + PLAN_STEPS * 2 + 1, 2 * d)  # plan, log sigma, score
            self.joint_agent_head = _mlp(d, FUTURE_STEPS * 2 + 1, 2 * d)

    # ------------------------------------------------------------------ encoding
    def _encode(self, x: dict[str, torch.Tensor]):
        B, A, H, _ = x["agents"].shape
        frames = self.agent_in(x["agents"]) + self.frame_pos
        frame_valid = x["agents"][..., -1] > 0
        pad = ~frame_valid.reshape(B * A, H)
        pad[:, -1] = False  # never a row with every key masked (an empty slot is ignored later anyway)
        agent_tok = self.temporal_attn(frames.reshape(B * A, H, -1), src_key_padding_mask=pad)[:, -1]
        agent_tok = agent_tok.reshape(B, A, -1) + self.agent_kind(x["agent_kind"]) + self.token_type.weight[2]
        pts = self.map_point(x["map"])
        pts = pts.masked_fill(x["map"][..., -1:] <= 0, -1e4).amax(2)
        map_tok = torch.where(x["map_valid"][..., None], pts, torch.zeros_like(pts))
        map_tok = map_tok + self.map_kind(x["map_kind"]) + self.token_type.weight[3]
        ego_tok = (self.ego_in(x["ego"]) + self.token_type.weight[0])[:, None]
        route_tok = (self.route_in(x["route"]) + self.token_type.weight[1])[:, None]
        parts, valid_parts = [ego_tok, route_tok, agent_tok, map_tok], [x["agent_valid"], x["map_valid"]]
        if self.cfg.observation == 2:
            parts[2] = agent_tok + self.agent_attr(x["agent_attr"])
            parts[3] = map_tok + self.map_attr(x["map_attr"])
            jp = self.map_point(x["junctions"]).masked_fill(x["junctions"][..., -1:] <= 0, -1e4).amax(2)
            parts.append(torch.where(x["junction_valid"][..., None], jp, torch.zeros_like(jp)) + self.token_type.weight[4])
            valid_parts.append(x["junction_valid"])
        tokens = torch.cat(parts, 1)
        always = torch.ones(B, 2, dtype=torch.bool, device=tokens.device)
        valid = torch.cat([always, *valid_parts], 1)
        return self.encoder(tokens, src_key_padding_mask=~valid), valid

    def anchors_for(self, anchors: torch.Tensor, x: dict[str, torch.Tensor]) -> torch.Tensor:
        """A head's anchors as metres travelled (B, M, T) for this batch's ego speeds."""
        if self.cfg.anchors == "progress":
            return anchors[None].expand(len(x["ego"]), -1, -1)
        return anchor_progress(anchors, x["ego"][:, 0] * NORM["speed_mps"])

    def _joint(self, ego: torch.Tensor, agents: torch.Tensor, agent_valid: torch.Tensor, anchors: torch.Tensor):
        """Agent-Mode Attention along each entity's (1+M) stack, then attention across the entities
        of each scene mode. Returns the updated embeddings and the mode tokens (B, 1+A, M, d)."""
        B, A, d = agents.shape
        M = self.cfg.joint_modes
        ent = torch.cat([ego[:, None], agents], 1)  # (B, 1+A, d)
        ego_modes = self.ego_joint_modes + self.anchor_in(anchors / 10.0)  # (B, M, d)
        modes = torch.cat([ego_modes[:, None],
                           self.agent_joint_modes[None, None].expand(B, A, M, d)], 1)  # (B, 1+A, M, d)
        stack = torch.cat([ent[:, :, None], ent[:, :, None] + modes], 2)  # (B, 1+A, 1+M, d)
        stack = self.agent_mode_attn(stack.reshape(B * (1 + A), 1 + M, d)).reshape(B, 1 + A, 1 + M, d)
        updated, mode_tok = stack[:, :, 0], stack[:, :, 1:]
        ent_valid = torch.cat([torch.ones(B, 1, dtype=torch.bool, device=agents.device), agent_valid], 1)
        per_mode = mode_tok.permute(0, 2, 1, 3).reshape(B * M, 1 + A, d)
        pad = (~ent_valid)[:, None].expand(B, M, 1 + A).reshape(B * M, 1 + A)
        per_mode = self.scene_mode_attn(per_mode, src_key_padding_mask=pad)
        return updated, per_mode.reshape(B, M, 1 + A, d).permute(0, 2, 1, 3)

    # ------------------------------------------------------------------ forward
    def forward(self, x: dict[str, torch.Tensor]) -> dict[str, torch.Tensor]:
        cfg = self.cfg
        memory, valid = self._encode(x)
        B, A = x["agents"].shape[:2]
        ego, agents = memory[:, 0], memory[:, 2 : 2 + A]
        out: dict[str, torch.Tensor] = {}
        here = x["agents"][:, :, -1, None, None, :2] * NORM["position_m"]  # each agent's present position (m)
        if cfg.joint:
            joint_anchors = self.anchors_for(self.joint_anchors, x)
            updated, mode_tok = self._joint(ego, agents, x["agent_valid"], joint_anchors)
            ego, agents = updated[:, 0], updated[:, 1:]
            je = self.joint_ego_head(mode_tok[:, 0])  # (B, M, .)
            out["joint_ego_mu"], out["joint_ego_spatial"] = _ego_plan(je[..., :PLAN_OUT], x["route_prior"], joint_anchors)
            out["joint_anchors"] = joint_anchors
            raw_sigma = je[..., PLAN_OUT:-1].reshape(B, -1, PLAN_STEPS, 2)
            out["joint_ego_log_sigma"] = (raw_sigma.clamp(*LOG_SIGMA) if cfg.joint_loss == "wta-nll"
                                          else torch.log(nn.functional.softplus(raw_sigma) + SIGMA_FLOOR))
            out["joint_ego_logits"] = je[..., -1]
            ja = self.joint_agent_head(mode_tok[:, 1:])  # (B, A, M, .)
            out["joint_agent_traj"] = here + ja[..., :-1].reshape(B, A, -1, FUTURE_STEPS, 2) * POS_SCALE
            out["joint_agent_logits"] = ja[..., -1]
        plan_anchors = self.anchors_for(self.plan_anchors, x)
        queries = self.plan_queries + self.anchor_in(plan_anchors / 10.0) + ego[:, None]
        q = self.plan_decoder(queries, memory, memory_key_padding_mask=~valid)
        p = self.plan_head(q)
        out["plan_temporal"], out["plan_spatial"] = _ego_plan(p[..., :-1], x["route_prior"], plan_anchors)
        out["plan_logits"] = p[..., -1]
        out["plan_anchors"] = plan_anchors
        out["agent_ahead"] = x["agent_valid"] & (x["agents"][:, :, -1, 0] * NORM["position_m"] > BEHIND_M)
        now = x["agents"][:, :, -1]
        out["agent_now"] = torch.cat([now[..., :2] * NORM["position_m"], now[..., 2:4], now[..., 5:6] * NORM["length_m"],
                                      now[..., 6:7] * NORM["width_m"]], -1)  # x, y, cos, sin, length, width (m)
        a = self.agent_head(agents).reshape(B, A, cfg.agent_modes, FUTURE_STEPS * 2 + 1)
        out["agent_traj"] = here + a[..., :-1].reshape(B, A, cfg.agent_modes, FUTURE_STEPS, 2) * POS_SCALE
        out["agent_logits"] = a[..., -1]
        return out


def take(x: torch.Tensor, idx: torch.Tensor, dim: int) -> torch.Tensor:
    """torch.take_along_dim for an idx of x's rank, broadcast explicitly: a gather, which the ONNX
    export of the plan (`model/export.py`) has and take_along_dim has not."""
    shape = list(x.shape)
    shape[dim] = idx.shape[dim]
    return torch.gather(x, dim, idx.expand(shape))


def pick(x: torch.Tensor, idx: torch.Tensor, dim: int) -> torch.Tensor:
    """x indexed along `dim` by idx, whose shape is x's up to dim (a (B,) idx picks one mode per row)."""
    shape = idx.shape + (1,) * (x.dim() - idx.dim())
    return take(x, idx.reshape(shape), dim).squeeze(dim)


def mode_collisions(modes: torch.Tensor, futures: torch.Tensor, agents: torch.Tensor) -> torch.Tensor:
    """(B, M) bool: ego mode m (B, M, T, 2) comes within COLLISION_RADIUS of some agent in
    `agents` (B, A) at the same time of its forecast (B, A, T, 2)."""
    d = torch.linalg.vector_norm(modes[:, :, None] - futures[:, None], dim=-1)  # (B, M, A, T)
    return ((d < COLLISION_RADIUS).any(-1) & agents[:, None]).any(-1)


def path_headings(traj: torch.Tensor, start: torch.Tensor, cos0: torch.Tensor, sin0: torch.Tensor):
    """(cos, sin) (..., T) of trajectories (..., T, 2) from `start` (..., 2): the direction of each
    step; a step under 5 cm keeps the heading before it (the first, (cos0, sin0) (...))."""
    d = traj - torch.cat([start[..., None, :], traj[..., :-1, :]], -2)
    n = torch.linalg.vector_norm(d, dim=-1)
    moving = n > 0.05
    steps = torch.arange(traj.shape[-2], device=traj.device).expand(n.shape)
    last = torch.cummax(torch.where(moving, steps, torch.full_like(steps, -1)), -1).values  # the last moving step
    u = d / n.clamp(min=1e-6)[..., None]
    u = take(u, last.clamp(min=0)[..., None], -2)
    first = torch.stack([cos0, sin0], -1)[..., None, :].expand(u.shape)
    u = torch.where((last >= 0)[..., None], u, first)
    return u[..., 0], u[..., 1]


def box_collisions(modes: torch.Tensor, futures: torch.Tensor, agents: torch.Tensor, agent_now: torch.Tensor) -> torch.Tensor:
    """(B, M) bool: the ego's box along mode m (B, M, T, 2) overlaps, at one time, the box of some
    agent in `agents` (B, A) along its forecast (B, A, T, 2); `agent_now` (B, A, 6) is each agent's
    present x, y, cos, sin, length and width (m). The separating-axis test of two rectangles."""
    zero = torch.zeros_like(modes[..., 0, 0])
    ec, es = path_headings(modes, torch.zeros_like(modes[..., 0, :]), torch.ones_like(zero), zero)  # (B, M, T)
    ac, as_ = path_headings(futures, agent_now[..., :2], agent_now[..., 2], agent_now[..., 3])  # (B, A, T)
    c = futures[:, None] - modes[:, :, None]  # (B, M, A, T, 2): the agent's centre from the ego's
    ec, es, ac, as_ = ec[:, :, None], es[:, :, None], ac[:, None], as_[:, None]
    hl, hw = 0.5 * agent_now[:, None, :, None, 4], 0.5 * agent_now[:, None, :, None, 5]
    el, ew = 0.5 * EGO_LENGTH, 0.5 * EGO_WIDTH
    sep = torch.zeros(c.shape[:-1], dtype=torch.bool, device=c.device)
    for (x, y) in ((ec, es), (-es, ec), (ac, as_), (-as_, ac)):  # the four axes
        reach = (el * (ec * x + es * y).abs() + ew * (-es * x + ec * y).abs()
                 + hl * (ac * x + as_ * y).abs() + hw * (-as_ * x + ac * y).abs())
        sep = sep | ((c[..., 0] * x + c[..., 1] * y).abs() > reach)
    return ((~sep).any(-1) & agents[:, None]).any(-1)


def likely_futures(out: dict[str, torch.Tensor]) -> torch.Tensor:
    """(B, A, T, 2): each agent's most likely marginal mode."""
    k = out["agent_logits"].argmax(-1)
    return take(out["agent_traj"], k[..., None, None, None], 2)[:, :, 0]


def chosen_plan(out: dict[str, torch.Tensor], cfg: ModelConfig) -> dict[str, torch.Tensor]:
    """The plan a policy follows: the most likely planning mode of the marginal head, as the paper
    drives, passed over for the next most likely when it meets an agent's most likely forecast and
    another mode does not (HiP-AD's collision re-score, `collision_rescore`); or, with drive "joint",
    mu of the most likely joint scene mode. Every mode and the agents' futures come with it."""
    if cfg.drive == "joint":
        m = out["joint_ego_logits"].argmax(-1)
        return {"temporal": pick(out["joint_ego_mu"], m, 1), "spatial": pick(out["joint_ego_spatial"], m, 1), "mode": m,
                "modes": out["joint_ego_mu"], "scores": out["joint_ego_logits"].softmax(-1),
                "agent_futures": pick(out["joint_agent_traj"], m, 2)}
    futures = likely_futures(out)
    logits = out["plan_logits"]
    if cfg.collision_rescore:
        if cfg.collision_test == "box":
            hit = box_collisions(out["plan_temporal"], futures, out["agent_ahead"], out["agent_now"])
        else:
            hit = mode_collisions(out["plan_temporal"], futures, out["agent_ahead"])
        logits = logits - 1e4 * (hit & ~hit.all(-1, keepdim=True)).float()
    m = logits.argmax(-1)
    return {"temporal": pick(out["plan_temporal"], m, 1), "spatial": pick(out["plan_spatial"], m, 1), "mode": m,
            "modes": out["plan_temporal"], "scores": logits.softmax(-1), "agent_futures": futures}
