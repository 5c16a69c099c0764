"""CaAD's imitation losses: winner-takes-all planning and marginal forecasting (HiP-AD), and the
joint module's interaction-set selection, ego-centric mode assignment, focal classification and
Gaussian NLL of the ego head."""

from __future__ import annotations

import math

import torch
import torch.nn.functional as F

from caad_sim.model.config import ModelConfig
from caad_sim.model.network import pick as _pick
from caad_sim.model.network import progress_of


def focal_loss(logits: torch.Tensor, target: torch.Tensor, gamma: float) -> torch.Tensor:
    """Softmax focal loss per row: -(1 - p_t)^gamma log p_t (Lin et al.); gamma 0 is cross-entropy."""
    logp = F.log_softmax(logits, -1).gather(-1, target[..., None])[..., 0]
    return -((1.0 - logp.exp()) ** gamma) * logp


def gaussian_nll(mu: torch.Tensor, log_sigma: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
    """Element-wise negative log-likelihood of `target` under N(mu, exp(log_sigma)^2)."""
    z = (target - mu) * torch.exp(-log_sigma)
    return 0.5 * z * z + log_sigma + 0.5 * math.log(2.0 * math.pi)


def _masked_ade(pred: torch.Tensor, gt: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
    """Mean L2 over valid steps. pred (..., T, 2), gt and mask broadcast to it; 0 where no step is valid."""
    d = torch.linalg.vector_norm(pred - gt, dim=-1) * mask
    return d.sum(-1) / mask.sum(-1).clamp(min=1.0)


def _point_to_path(points: torch.Tensor, path: torch.Tensor) -> torch.Tensor:
    """Distance from points (B, N, 2) to the polyline path (B, P, 2): (B, N)."""
    a, b = path[:, :-1], path[:, 1:]  # (B, S, 2)
    ab = b - a
    ap = points[:, :, None] - a[:, None]  # (B, N, S, 2)
    t = ((ap * ab[:, None]).sum(-1) / (ab * ab).sum(-1).clamp(min=1e-9)[:, None]).clamp(0.0, 1.0)
    closest = a[:, None] + t[..., None] * ab[:, None]
    return torch.linalg.vector_norm(points[:, :, None] - closest, dim=-1).amin(-1)


def interaction_set(agent_traj: torch.Tensor, agent_valid: torch.Tensor, ego_spatial: torch.Tensor,
                    ego_temporal: torch.Tensor, cue: str, radius: float) -> torch.Tensor:
    """CaAD's interaction-relevant agents: some marginal mode of the agent (B, A, K, T, 2) comes
    within `radius` of the ego's ground-truth spatial path (the path from the ego, every point
    at any time), or, with the temporal cue, of the ego's temporal trajectory at the same time."""
    B, A, K, T, _ = agent_traj.shape
    if cue == "spatial":
        path = torch.cat([torch.zeros_like(ego_spatial[:, :1]), ego_spatial], 1)
        d = _point_to_path(agent_traj.reshape(B, A * K * T, 2), path).reshape(B, A, K, T)
    else:
        d = torch.linalg.vector_norm(agent_traj - ego_temporal[:, None, None, :T], dim=-1)
    return (d < radius).any(-1).any(-1) & agent_valid


def ego_centric_mode(ego_mu: torch.Tensor, gt_temporal: torch.Tensor) -> torch.Tensor:
    """m* = argmin over scene modes of the ego trajectory's error (B, M, T, 2) -> (B,)."""
    return torch.linalg.vector_norm(ego_mu - gt_temporal[:, None], dim=-1).mean(-1).argmin(-1)


def anchor_mode(anchors: torch.Tensor, gt_temporal: torch.Tensor) -> torch.Tensor:
    """The index of the speed-profile anchor (B, M, T), as metres travelled, nearest the
    trajectory's own progress (B,)."""
    return (anchors - progress_of(gt_temporal)[:, None]).abs().mean(-1).argmin(-1)


def caad_loss(out: dict, batch: dict, cfg: ModelConfig) -> tuple[torch.Tensor, dict[str, float]]:
    """The total imitation loss and its parts. batch: gt_temporal (B, T, 2), gt_spatial (B, P, 2),
    agent_future (B, A, T, 2), agent_future_mask (B, A, T), agent_valid (B, A)."""
    gt_t, gt_s = batch["gt_temporal"], batch["gt_spatial"]
    fut, fmask = batch["agent_future"], batch["agent_future_mask"].float()
    g = cfg.focal_gamma
    parts: dict[str, torch.Tensor] = {}
    # planning head: the mode whose speed-profile anchor is nearest the expert's (HiP-AD assigns on
    # its anchors, so the classification target does not move with the predictions)
    k = anchor_mode(out["plan_anchors"], gt_t)
    parts["plan_reg"] = ((_pick(out["plan_temporal"], k, 1) - gt_t).abs().mean((1, 2))
                         + (_pick(out["plan_spatial"], k, 1) - gt_s).abs().mean((1, 2))).mean()
    parts["plan_cls"] = focal_loss(out["plan_logits"], k, g).mean()
    # marginal forecasting: each agent's best of K
    has_future = batch["agent_valid"] & (fmask.sum(-1) > 0)
    w = has_future.float()
    n_agents = w.sum().clamp(min=1.0)
    ade = _masked_ade(out["agent_traj"], fut[:, :, None], fmask[:, :, None])  # (B, A, K)
    ka = ade.argmin(-1)
    err = ((_pick(out["agent_traj"], ka, 2) - fut).abs().sum(-1) * fmask).sum(-1) / fmask.sum(-1).clamp(min=1.0)
    parts["agent_reg"] = (err * w).sum() / n_agents
    parts["agent_cls"] = (focal_loss(out["agent_logits"], ka, g) * w).sum() / n_agents
    total = cfg.w_reg * parts["plan_reg"] + cfg.w_cls * parts["plan_cls"] \
        + cfg.w_agents * (cfg.w_reg * parts["agent_reg"] + cfg.w_cls * parts["agent_cls"])
    if cfg.joint:
        selected = interaction_set(out["agent_traj"].detach(), has_future, gt_s, gt_t, cfg.selection,
                                   cfg.interaction_radius)
        jade = _masked_ade(out["joint_agent_traj"], fut[:, :, None], fmask[:, :, None])  # (B, A, M)
        ego_err = torch.linalg.vector_norm(out["joint_ego_mu"] - gt_t[:, None], dim=-1).mean(-1)  # (B, M)
        robust = cfg.joint_loss == "robust"
        if cfg.ego_centric:
            # robust: the mode of the ego's speed anchor, a target that does not move with the
            # predictions (winner-takes-all on them let a mode that won early win for good)
            m_star = anchor_mode(out["joint_anchors"], gt_t) if robust else ego_err.argmin(-1)
        else:  # the conventional rule: the mode best for the ego and the selected agents together
            m_star = (ego_err + (jade * selected[..., None]).sum(1)).argmin(-1)
        own = jade.argmin(-1)  # non-selected agents: their own best mode
        mode = torch.where(selected, m_star[:, None], own)
        mu, log_sigma = _pick(out["joint_ego_mu"], m_star, 1), _pick(out["joint_ego_log_sigma"], m_star, 1)
        if robust:  # L1 moves mu; the NLL on a detached mu only fits sigma (its 1/sigma^2 cannot blow up mu)
            parts["joint_ego_nll"] = (mu - gt_t).abs().mean() + 0.1 * gaussian_nll(mu.detach(), log_sigma, gt_t).mean()
        else:
            parts["joint_ego_nll"] = gaussian_nll(mu, log_sigma, gt_t).mean()
        parts["joint_ego_path"] = (_pick(out["joint_ego_spatial"], m_star, 1) - gt_s).abs().mean()
        parts["joint_ego_cls"] = focal_loss(out["joint_ego_logits"], m_star, g).mean()
        jerr = ((_pick(out["joint_agent_traj"], mode, 2) - fut).abs().sum(-1) * fmask).sum(-1) / fmask.sum(-1).clamp(min=1.0)
        parts["joint_agent_reg"] = (jerr * w).sum() / n_agents
        parts["joint_agent_cls"] = (focal_loss(out["joint_agent_logits"], mode, g) * w).sum() / n_agents
        parts["selected_agents"] = selected.float().sum() / len(gt_t)
        total = total + cfg.w_joint * (cfg.w_reg * (parts["joint_ego_nll"] + parts["joint_ego_path"])
                                       + cfg.w_cls * parts["joint_ego_cls"]
                                       + cfg.w_agents * (cfg.w_reg * parts["joint_agent_reg"]
                                                         + cfg.w_cls * parts["joint_agent_cls"]))
    return total, {k: float(v.detach()) for k, v in parts.items()}
