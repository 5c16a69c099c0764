"""The scores: ego progress and oncoming progress, PDMS v1.1 (`pdm_score`) and CaAD's continuous
reward (`caad_reward`)."""

from __future__ import annotations

import numpy as np

from caad_sim.metrics.pdms.base import AgentFutures, Areas, EgoTrajectories, PDMParams, PDMResult
from caad_sim.metrics.pdms.collisions import no_collision, time_to_collision
from caad_sim.metrics.pdms.comfort import comfort_continuous, comfort_signals, comfortable
from caad_sim.metrics.pdms.map import PDMMap, ego_areas


def oncoming_progress(ego: EgoTrajectories, areas: Areas, p: PDMParams) -> np.ndarray:
    """(B,) the most centre travel in oncoming lanes within any window of ddc_horizon_s."""
    d = np.zeros(ego.shape)
    d[:, 1:] = np.hypot(np.diff(ego.x, axis=1), np.diff(ego.y, axis=1))
    d = np.where(areas.oncoming, d, 0.0)
    h = int(round(p.ddc_horizon_s / p.dt))
    c = np.concatenate([np.zeros((d.shape[0], 1)), np.cumsum(d, axis=1)], axis=1)
    idx = np.arange(d.shape[1])
    window = c[:, idx + 1] - c[:, np.maximum(idx - h, 0)]  # steps max(0, t-h) .. t
    return window.max(axis=1)


def progress(ego: EgoTrajectories, m: PDMMap) -> np.ndarray:
    """(B,) metres along the centreline from the first to the last centre, at least 0."""
    s, _ = m.centreline.project(np.stack([ego.x[:, [0, -1]], ego.y[:, [0, -1]]], -1))
    return np.maximum(s[:, 1] - s[:, 0], 0.0)


def _normalised_progress(raw, multiplier, groups, threshold):
    """EP: progress over the best multiplier-masked progress of the trajectory's group; a group
    whose best is under the threshold gets 1 (0 where the multiplier is 0)."""
    g = np.zeros(len(raw), dtype=int) if groups is None else np.unique(groups, return_inverse=True)[1]
    best = np.zeros(g.max() + 1 if len(g) else 0)
    np.maximum.at(best, g, raw * multiplier)
    return _progress_against(raw, multiplier, best[g], threshold)  # the group's best: the cap at 1 never binds


def _score_parts(ego, agents, m, p):
    if agents.x.shape[1] < ego.shape[1]:
        raise ValueError(f"agent futures have {agents.x.shape[1]} steps, fewer than the ego's {ego.shape[1]}")
    areas = ego_areas(ego, m)
    nc, coll_step = no_collision(ego, agents, areas, p)
    ttc, ttc_step = time_to_collision(ego, agents, areas, p)
    return areas, nc, coll_step, ttc, ttc_step, oncoming_progress(ego, areas, p), progress(ego, m), comfort_signals(ego, p.dt)


def pdm_score(ego: EgoTrajectories, agents: AgentFutures, m: PDMMap, p: PDMParams = PDMParams(),
              groups: np.ndarray | None = None) -> PDMResult:
    """NAVSIM v1.1's PDMS of each trajectory; EP is normalised within each group (default: the
    whole batch, as NAVSIM scores [PDM-Closed, agent] together)."""
    areas, nc, coll_step, ttc, ttc_step, onc, raw, sig = _score_parts(ego, agents, m, p)
    dac = (~areas.non_drivable.any(axis=1)).astype(float)
    ddc = np.select([onc < p.ddc_compliance, onc < p.ddc_violation], [1.0, 0.5], 0.0)
    multi = nc * dac
    ep = _normalised_progress(raw, multi, groups, p.progress_threshold)
    c = comfortable(sig)
    weighted = (p.w_ttc * ttc + p.w_ep * ep + p.w_comfort * c + p.w_ddc * ddc) / (p.w_ttc + p.w_ep + p.w_comfort + p.w_ddc)
    return PDMResult(nc, dac, ddc, ep, ttc, c, multi * weighted, raw, coll_step, ttc_step, onc, areas)


def _progress_against(raw, multiplier, reference, threshold):
    """EP against a reference progress per trajectory (the expert's logged plan of its row, as NAVSIM
    normalises against PDM-Closed): the fraction of it made, at most 1; a reference under the
    threshold gives 1 (0 where the multiplier is 0). Going faster than the expert earns nothing more."""
    masked = raw * multiplier
    ok = reference > threshold
    return np.where(ok, np.minimum(masked / np.where(ok, reference, 1.0), 1.0), np.where(multiplier == 0.0, 0.0, 1.0))


def caad_reward(ego: EgoTrajectories, agents: AgentFutures, m: PDMMap, p: PDMParams = PDMParams(),
                groups: np.ndarray | None = None, progress_ref: np.ndarray | None = None) -> PDMResult:
    """CaAD's continuous training reward (appendix A): NC binary, DAC the in-area fraction of
    steps 1..T, DD linear from 1 at 2 m to 0 at 6 m of oncoming progress, TTC the first
    infraction step over the horizon, comfort min_k exp(-Δ_k/α_k); NC·DAC·DD times
    (5·EP + 5·TTC + 2·C)/12, EP normalised within each group (its G rollouts), or with
    `progress_ref` (B,) against that reference progress of each trajectory."""
    areas, nc, coll_step, ttc, ttc_step, onc, raw, sig = _score_parts(ego, agents, m, p)
    T = ego.shape[1] - 1
    nc = (nc == 1.0).astype(float)
    dac = 1.0 - areas.non_drivable[:, 1:].mean(axis=1)
    dd = np.clip(1.0 - (onc - p.ddc_compliance) / (p.ddc_violation - p.ddc_compliance), 0.0, 1.0)
    ttc = np.minimum(ttc_step, T) / T
    multi = nc * dac * dd
    ep = (_normalised_progress(raw, multi, groups, p.progress_threshold) if progress_ref is None
          else _progress_against(raw, multi, np.asarray(progress_ref, dtype=float), p.progress_threshold))
    c = comfort_continuous(sig)
    weighted = (p.w_ttc * ttc + p.w_ep * ep + p.w_comfort * c) / (p.w_ttc + p.w_ep + p.w_comfort)
    return PDMResult(nc, dac, dd, ep, ttc, c, multi * weighted, raw, coll_step, ttc_step, onc, areas)
