"""Batched scoring of rollouts, the shape of PDM-Closed's scorer: multiplicative no-collision and
drivable-area terms, weighted progress, time-to-collision, lane keeping and comfort."""

from __future__ import annotations

from enum import IntEnum

import numpy as np
import shapely

from caad_sim import STEP_S
from caad_sim.core.comfort import COMFORT_BOUNDS
from caad_sim.geometry.boxes import box_corners, boxes_overlap
from caad_sim.policies.expert.config import DEFAULT, Scoring


def first_collision(ex, ey, eyaw, ev, ego_len, ego_wid, ax, ay, ayaw, alen, awid, ignore,
                    margin: tuple[float, float] = DEFAULT.scoring.ego_margin):
    """Step index of the first at-fault overlap per proposal (T+1 = none).

    e*: (P, T+1); a*: (A, T+1); ignore: (A,) agents already overlapping at t = 0; `margin`: m
    added to the ego's length and width (room for tracking error). An overlap does not count
    while the ego stands still."""
    P, T1 = ex.shape
    if ax.shape[0] == 0:
        return np.full(P, T1)
    hit: np.ndarray = boxes_overlap(ex[:, None], ey[:, None], eyaw[:, None], ego_len + margin[0], ego_wid + margin[1],
                        ax[None], ay[None], ayaw[None], alen[None, :, None], awid[None, :, None])  # (P, A, T)
    # An agent straight behind us (same lane) that runs into us is its fault; one beside or behind
    # in the lane we move into is ours (we cut in).
    c, s = np.cos(eyaw)[:, None], np.sin(eyaw)[:, None]
    dx, dy = ax[None] - ex[:, None], ay[None] - ey[:, None]
    rx, ry = dx * c + dy * s, -dx * s + dy * c
    rear_end = (rx < -0.25 * ego_len) & (np.abs(ry) < 0.5 * ego_wid)
    hit &= ~rear_end & (ev[:, None] > 0.05) & ~ignore[None, :, None]
    any_t = np.any(hit, axis=1)  # (P, T)
    return np.where(np.any(any_t, axis=1), np.argmax(any_t, axis=1), T1)


def drivable(ex, ey, eyaw, ego_len, ego_wid, area, every: int = 5) -> np.ndarray:
    corners = box_corners(ex[:, ::every], ey[:, ::every], eyaw[:, ::every], ego_len, ego_wid)  # (P, t, 4, 2)
    inside = shapely.contains_xy(area, corners[..., 0], corners[..., 1])
    return inside.all(axis=(1, 2))


class Term(IntEnum):
    """The weighted terms of a proposal's score, in PDM-Closed's order."""

    PROGRESS = 0  # ego progress, normalised by the best collision-free proposal
    TTC = 1  # no collision within the config's ttc_horizons at constant velocity
    LANE = 2  # lane preference (lane_preference)
    COMFORT = 3  # acceleration within Bench2Drive's comfort bounds throughout




def lane_preference(path_targets, preferred_target: float, opposite_target: float | None = None,
                    opposite_committed: bool = False, make_way: bool = False) -> np.ndarray:
    """(P,) in [0, 1]: our lane best, nudges and neighbour lanes less; the oncoming lane only to
    get round a blocked lane (low to enter it, high to finish the pass once beside the obstacle);
    a bonus for keeping the last choice; and any lane but ours while an emergency vehicle comes
    up behind."""
    off = np.abs(path_targets)
    lane = np.select([off < 0.25, off < 0.75, off < 1.5], [1.0, 0.8, 0.6], 0.4)
    if opposite_target is not None:
        lane = np.where(np.abs(path_targets - opposite_target) < 0.25, 0.9 if opposite_committed else 0.1, lane)
    lane = np.where(np.abs(path_targets - preferred_target) < 0.25, np.minimum(lane + 0.3, 1.0), lane)
    if make_way:
        lane = np.where(np.abs(path_targets) < 1.5, 0.0, 1.0)
    return lane


def score(roll, agents, ego_len, ego_wid, area, lane, ignore, ttc_ignore, cfg: Scoring = DEFAULT.scoring):
    """Scores (P,), the multiplicative mask (P,) and the first collision step (P,).
    lane: lane_preference of each proposal; ignore: (A,) agents left out of the collision check
    (those we already overlap); ttc_ignore: (A,) left out of the time-to-collision term too (once
    we are committed to passing parked cars through the oncoming lane, the straight-ahead
    projection would otherwise freeze us beside them; the collision check still covers them)."""
    ax, ay, ayaw, alen, awid = agents
    T1 = roll.x.shape[1]
    coll = first_collision(roll.x, roll.y, roll.yaw, roll.v, ego_len, ego_wid, ax, ay, ayaw, alen, awid, ignore,
                           cfg.ego_margin)
    nc = coll >= T1
    dac = drivable(roll.x, roll.y, roll.yaw, ego_len, ego_wid, area)
    multi = nc & dac
    if not np.any(multi):  # already off the drivable area (a tight corner): stay collision-free at least
        multi = nc
    progress = roll.u[:, -1] - roll.u[:, 0]
    best = progress[multi].max() if np.any(multi) else progress.max()
    terms = np.zeros((len(Term), len(progress)))
    terms[Term.PROGRESS] = np.clip(progress / best, 0.0, 1.0) if best > 5.0 else np.ones_like(progress)
    terms[Term.TTC] = 1.0
    for h in cfg.ttc_horizons:
        fx = roll.x[:, :-h] + roll.v[:, :-h] * h * STEP_S * np.cos(roll.yaw[:, :-h])
        fy = roll.y[:, :-h] + roll.v[:, :-h] * h * STEP_S * np.sin(roll.yaw[:, :-h])
        if ax.shape[0]:
            c = first_collision(fx[:, ::2], fy[:, ::2], roll.yaw[:, :-h:2], roll.v[:, :-h:2], ego_len, ego_wid,
                                ax[:, h::2], ay[:, h::2], ayaw[:, h::2], alen, awid, ttc_ignore, cfg.ego_margin)
            terms[Term.TTC] = np.where(c < fx[:, ::2].shape[1], 0.0, terms[Term.TTC])
    terms[Term.LANE] = lane
    lo, hi = COMFORT_BOUNDS["lon_accel"]
    terms[Term.COMFORT] = ((roll.accel > lo) & (roll.accel < hi)).all(axis=1)
    weights = np.array(cfg.weights)  # indexed by Term
    weighted = sum(weights[t] * terms[t] for t in Term) / weights.sum()  # summed in Term order
    return multi * weighted, multi, coll
