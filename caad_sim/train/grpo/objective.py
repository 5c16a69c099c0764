"""GRPO's objective: advantages z-scored within each (row, mode) group and truncated, the clipped
surrogate, and the Gaussian log-likelihood of the ego rollouts."""

from __future__ import annotations

import math

# ---------------------------------------------------------------------------------------------
# the objective


def truncated_advantages(rewards, collided, eps: float = 1e-4):
    """(..., G) rewards of each group -> advantages z-scored within the group (sample std) and
    truncated: -1 where the rollout collided, max(0, A) otherwise (DiffusionDriveV2, CaAD)."""
    import torch

    mean = rewards.mean(-1, keepdim=True)
    std = rewards.std(-1, keepdim=True)
    a = (rewards - mean) / (std + eps)
    return torch.where(collided, torch.full_like(a, -1.0), a.clamp(min=0.0))


def clipped_objective(logp, logp_old, adv, eps: float):
    """GRPO's clipped surrogate, to minimise: -mean(min(r A, clip(r, 1-eps, 1+eps) A)), r = pi/pi_old."""
    import torch

    ratio = torch.exp(logp - logp_old)
    return -torch.minimum(ratio * adv, ratio.clamp(1.0 - eps, 1.0 + eps) * adv).mean()


def gaussian_logp(x, mu, sigma):
    """log N(x; mu, sigma^2) summed over the trajectory's steps and coordinates (..., T, 2) -> (...)."""
    z = (x - mu) / sigma
    return (-0.5 * z * z - sigma.log() - 0.5 * math.log(2.0 * math.pi)).sum((-1, -2))
