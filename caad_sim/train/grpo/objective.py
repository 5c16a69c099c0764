"""GRPO's objective: advantages z-scored within each row's group and truncated, the clipped
surrogate, and the log-likelihood of the ego's samples (noise correlated over the horizon)."""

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


WHITE = 0.25  # the share of each step's noise variance that is independent of the other steps


def time_correlation(steps: int, dt: float, length_s: float):
    """(L, L^-1) of the squared-exponential correlation of a trajectory's noise over `steps` steps
    `dt` apart, with correlation length `length_s` (0: independent steps), plus an independent
    share WHITE. A sample mu + sigma L eps bends smoothly over seconds instead of jittering waypoint
    by waypoint; each step's noise keeps the standard deviation sigma."""
    import torch

    if length_s <= 0.0:
        eye = torch.eye(steps)
        return eye, eye
    t = torch.arange(steps, dtype=torch.float64) * dt
    k = torch.exp(-0.5 * ((t[:, None] - t[None, :]) / length_s) ** 2)
    # a quarter of the variance independent per step: the smooth kernel alone is so ill-conditioned
    # that the score (x - mu) K^-1 points along rough directions the samples hardly explore
    k = (1.0 - WHITE) * k + WHITE * torch.eye(steps, dtype=torch.float64)
    chol = torch.linalg.cholesky(k)
    return chol.float(), torch.linalg.inv(chol).float()


def correlated_logp(x, mu, sigma, chol_inv):
    """log N(x; mu, sigma L L^T sigma) of trajectories (..., T, 2), the noise correlated over T by
    L (time_correlation) and independent between the coordinates -> (...)."""
    import torch

    w = torch.einsum("ts,...sc->...tc", chol_inv, (x - mu) / sigma)
    log_det = x.shape[-1] * chol_inv.diagonal().log().sum()  # log |L^-1| once per coordinate
    return (-0.5 * w * w - sigma.log() - 0.5 * math.log(2.0 * math.pi)).sum((-1, -2)) + log_det
