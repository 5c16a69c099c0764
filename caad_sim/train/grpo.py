"""`caad-sim train --stage rl`: CaAD's causality-aware policy alignment, GRPO on the ego policy.

For each training row and each joint scene mode m, G ego rollouts are drawn from the Gaussian
ego head N(mu_m, sigma_m) (sigma floored), and scored with CaAD's continuous reward
(metrics/pdms/, `caad_reward`) against the agents' futures of the same mode (the joint head's
prediction) or, with `futures: logged`, the logged ones. Advantages are z-scored within each
(row, mode) group and truncated (-1 for an at-fault collision, max(0, A) otherwise); the clipped
objective moves the ego policy, and the imitation loss (with its supervised forecasting) keeps the
model anchored. Model A, the Base model (no joint module), runs the same loop on its marginal
planning modes, around which it has no sigma: a fixed one (`base_sigma`) is used.

The map of a row is what its Observation holds (docs/training.md, "GRPO"): each driving lane
polyline widened to a lane's width, the on-route lanes those the route runs along, the drivable
area the union of the driving and parking lanes; rollouts and futures at 0.5 s are interpolated to
the scorer's 0.1 s, as NAVSIM interpolates its 2 Hz poses."""

from __future__ import annotations

import logging
import math
import time
from pathlib import Path
from typing import Annotated, Literal

import numpy as np
import shapely
from pydantic import Field

from caad_sim import __version__, logs
from caad_sim.atomic import staged_folder, write_json_atomic
from caad_sim.core.errors import SpecError
from caad_sim.core.types import AGENT_KINDS, LANE_KINDS
from caad_sim.metrics.pdms import AgentFutures, EgoTrajectories, PDMMap, PDMParams, caad_reward, lane_polygon
from caad_sim.scenario.models import Strict, validated

log = logging.getLogger(__name__)

LANE_WIDTH = 3.5  # m: the Observation carries lane centrelines, not widths
ON_ROUTE_M = 1.0  # a lane whose points mostly lie this close to the route is on the route
DT = PDMParams.dt  # the PDMS grid the reward scores on
STEPS_05 = 8  # the head's 0.5 s steps
STATIC = AGENT_KINDS.index("static")


class RLConfig(Strict):
    """GRPO settings (docs/training.md gives the choices and where they come from)."""

    steps: Annotated[int, Field(ge=1, le=100000)] = 200
    rows_per_step: Annotated[int, Field(ge=1, le=512)] = 8
    group_size: Annotated[int, Field(ge=2, le=64)] = 8  # G rollouts per (row, mode)
    clip_eps: Annotated[float, Field(gt=0.0, le=1.0)] = 0.2
    inner_epochs: Annotated[int, Field(ge=1, le=16)] = 2  # updates on one batch of rollouts (so the clip acts)
    sigma_floor: Annotated[float, Field(gt=0.0, le=5.0)] = 0.1  # m
    base_sigma: Annotated[float, Field(gt=0.0, le=5.0)] = 0.5  # m: Model A's fixed sigma
    lr: Annotated[float, Field(gt=0.0, le=1.0)] = 2e-5
    # the anchor: on labels that show the expert's gap waits it lifts the held-out reward from 0.51
    # (no anchor) to 0.72; on the older labels it pulled the policy into the flows (docs/training.md)
    il_weight: Annotated[float, Field(ge=0.0, le=100.0)] = 1.0
    futures: Literal["predicted", "logged"] = "logged"
    eval_every: Annotated[int, Field(ge=1, le=100000)] = 50
    eval_rows: Annotated[int, Field(ge=1, le=100000)] = 256
    grad_clip: Annotated[float, Field(gt=0.0, le=100.0)] = 5.0
    heldout_fraction: Annotated[float, Field(ge=0.0, lt=1.0)] = 0.1
    seed: Annotated[int, Field(ge=0, le=2**31 - 1)] = 0
    threads: Annotated[int, Field(ge=1, le=64)] = 2


def load_rl_config(ref: str | None) -> RLConfig:
    if ref is None:
        return RLConfig()
    path = Path(ref)
    if path.suffix in (".yaml", ".yml") and path.is_file():
        from caad_sim.scenario.spec import load_yaml

        return validated(RLConfig, load_yaml(path) or {}, path)
    raise SpecError("--rl-config", "rl-config", "a YAML file of RLConfig fields", ref)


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


# ---------------------------------------------------------------------------------------------
# the reward of rollouts in an Observation's ego frame


def row_map(cols: dict, i: int) -> PDMMap:
    kinds = np.asarray(cols["map_kind"][i])
    polys, mask = np.asarray(cols["map_polylines"][i], dtype=float), np.asarray(cols["map_mask"][i], dtype=bool)
    route = np.asarray(cols["route"][i], dtype=float)[np.asarray(cols["route_mask"][i], dtype=bool)]
    route = np.vstack([[0.0, 0.0], route[1:]]) if len(route) > 1 else np.array([[0.0, 0.0], [2.0, 0.0]])
    route_line = shapely.LineString(route)
    lanes, on_route, areas = [], [], []
    for k in range(len(kinds)):
        pts = polys[k][mask[k]]
        if kinds[k] < 0 or len(pts) < 2:
            continue
        poly = lane_polygon(pts, LANE_WIDTH)
        if kinds[k] == LANE_KINDS.index("driving"):
            lanes.append(poly)
            near = shapely.distance(route_line, shapely.points(pts)) < ON_ROUTE_M
            on_route.append(bool(near.mean() >= 0.5))
        if kinds[k] in (LANE_KINDS.index("driving"), LANE_KINDS.index("parking")):
            areas.append(poly)
    corridor = lane_polygon(route, LANE_WIDTH)  # the route itself is always drivable and on-route
    lanes.append(corridor)
    on_route.append(True)
    return PDMMap.from_polygons(lanes, on_route, shapely.union_all(areas + [corridor]), [], route)


def _upsample(points05: np.ndarray, start: np.ndarray) -> np.ndarray:
    """(..., 8, 2) at 0.5 s with the (..., 2) start -> (..., 41, 2) at 0.1 s, linearly."""
    start = np.broadcast_to(start, points05.shape[:-2] + (2,))
    full = np.concatenate([start[..., None, :], points05], -2)
    t01 = np.arange(STEPS_05 * 5 + 1) * DT
    k = np.minimum((t01 / 0.5 + 1e-9).astype(int), STEPS_05 - 1)
    w = ((t01 - k * 0.5) / 0.5)[:, None]
    return full[..., k, :] * (1.0 - w) + full[..., k + 1, :] * w


def _kinematics(xy: np.ndarray, yaw0: np.ndarray, v0: np.ndarray):
    """Heading, speed and longitudinal acceleration of (..., T, 2) positions at DT."""
    d = np.diff(xy, axis=-2)
    speed = np.linalg.norm(d, axis=-1) / DT
    speed = np.concatenate([np.asarray(v0)[..., None], speed], -1)
    heading = np.arctan2(d[..., 1], d[..., 0])
    heading = np.concatenate([np.broadcast_to(np.asarray(yaw0)[..., None], heading[..., :1].shape), heading], -1)
    # where it does not move, the last heading it had (step 0 holds its own)
    last = np.maximum.accumulate(np.where(speed > 0.2, np.arange(heading.shape[-1]), 0), axis=-1)
    heading = np.unwrap(np.take_along_axis(heading, last, -1), axis=-1)
    accel = np.gradient(speed, DT, axis=-1)
    return heading, speed, accel


def rollout_rewards(traj05: np.ndarray, agents05: np.ndarray, agents_valid: np.ndarray, cols: dict, i: int,
                    pdm_map: PDMMap, params: PDMParams):
    """CaAD's reward and at-fault collision (M, G) of rollouts (M, G, 8, 2) of row i, those of
    mode m against agents' futures (M, A, 8, 2) with (M, A, 8) validity, all in the row's ego frame
    at 0.5 s. One scorer call: each mode is a scene of its own, its G rollouts a group for EP."""
    M, G = traj05.shape[:2]
    v0 = float(cols["ego_status"][i][0])
    ego_xy = _upsample(traj05.reshape(M * G, STEPS_05, 2), np.zeros(2))
    yaw, speed, accel = _kinematics(ego_xy, np.zeros(M * G), np.full(M * G, v0))
    scene = np.repeat(np.arange(M), G)
    ego = EgoTrajectories(ego_xy[..., 0], ego_xy[..., 1], yaw, speed, accel, scene=scene)
    A = agents05.shape[1]
    now = np.asarray(cols["agents"][i], dtype=float)[:A, -1]  # x, y, cos, sin, speed, length, width
    keep = agents_valid[0, :, 0] & (now[:, 5] > 0)
    n = int(keep.sum())
    if n == 0:
        futures = AgentFutures.empty(ego_xy.shape[1])
    else:
        a_xy = _upsample(agents05[:, keep].reshape(M * n, STEPS_05, 2), np.tile(now[keep, :2], (M, 1)))
        a_yaw, a_speed, _ = _kinematics(a_xy, np.tile(np.arctan2(now[keep, 3], now[keep, 2]), M),
                                        np.tile(now[keep, 4], M))
        valid = np.concatenate([np.ones((M * n, 1), dtype=bool), agents_valid[:, keep].reshape(M * n, STEPS_05)], 1)
        present = valid[:, np.minimum((np.arange(a_xy.shape[1]) + 4) // 5, STEPS_05)]
        kinds = np.tile(np.asarray(cols["agents_kind"][i])[:A][keep], M)
        futures = AgentFutures(a_xy[..., 0], a_xy[..., 1], a_yaw, a_speed, np.tile(now[keep, 5], M),
                               np.tile(now[keep, 6], M), kinds != STATIC, present, scene=np.repeat(np.arange(M), n))
    res = caad_reward(ego, futures, pdm_map, params, groups=scene)
    return res.score.reshape(M, G), (res.nc < 1.0).reshape(M, G)


# ---------------------------------------------------------------------------------------------
# the loop


def policy_heads(out: dict, joint: bool, base_sigma: float):
    """(mu, sigma) of the ego's Gaussian per scene mode (B, M, 8, 2)."""
    import torch

    if joint:
        return out["joint_ego_mu"], out["joint_ego_log_sigma"].exp()
    mu = out["plan_temporal"]
    return mu, torch.full_like(mu, base_sigma)


def mode_futures(out: dict, batch: dict, joint: bool, futures: str):
    """The agents' futures each mode's rollouts are scored against: (B, A, M, 8, 2) and (B, A, M, 8)."""
    import torch

    if futures == "logged" or not joint:
        if futures == "predicted":  # the Base model: each agent's most likely marginal mode, in every plan mode
            k = out["agent_logits"].argmax(-1)
            f = torch.take_along_dim(out["agent_traj"], k[..., None, None, None], 2)[:, :, 0]
            valid = batch["agent_valid"][..., None].expand(*f.shape[:3])
        else:
            f, valid = batch["agent_future"], batch["agent_future_mask"]
        M = out["joint_ego_mu"].shape[1] if joint else out["plan_temporal"].shape[1]
        return f[:, :, None].expand(-1, -1, M, -1, -1), valid[:, :, None].expand(-1, -1, M, -1)
    f = out["joint_agent_traj"]
    return f, batch["agent_valid"][:, :, None, None].expand(*f.shape[:4])


class RewardCache:
    """Each row's map, built once."""

    def __init__(self, cols: dict):
        self.cols, self.maps = cols, {}

    def map(self, i: int) -> PDMMap:
        if i not in self.maps:
            self.maps[i] = row_map(self.cols, i)
        return self.maps[i]


def grpo_step(model, opt, batch: dict, rows: np.ndarray, cache: RewardCache, cfg: RLConfig, gen, params=None,
              reward_fn=None) -> dict[str, float]:
    """One GRPO update on a batch: sample G rollouts per (row, mode), score them, update
    `inner_epochs` times. `reward_fn(rollouts (G, 8, 2), b, m, out) -> (rewards, collided)` replaces
    the reward (tests). Returns the batch's mean reward and the losses."""
    import torch

    from caad_sim.model.losses import caad_loss

    params = params or PDMParams()
    joint = model.cfg.drive == "joint"  # the head that drives is the one the policy gradient moves
    with torch.no_grad():
        out = model(batch)
        mu, sigma = policy_heads(out, joint, cfg.base_sigma)
        sigma = sigma.clamp(min=cfg.sigma_floor)
        B, M = mu.shape[:2]
        noise = torch.randn((B, M, cfg.group_size) + tuple(mu.shape[2:]), generator=gen)
        samples = mu[:, :, None] + sigma[:, :, None] * noise  # (B, M, G, 8, 2)
        logp_old = gaussian_logp(samples, mu[:, :, None], sigma[:, :, None])
        fut, fvalid = mode_futures(out, batch, joint, cfg.futures)
    rewards = np.zeros((B, M, cfg.group_size))
    collided = np.zeros((B, M, cfg.group_size), dtype=bool)
    s_np, f_np, v_np = samples.double().numpy(), fut.double().numpy(), fvalid.numpy()
    for b in range(B):
        if reward_fn is not None:
            for m in range(M):
                rewards[b, m], collided[b, m] = reward_fn(s_np[b, m], b, m, out)
        else:
            rewards[b], collided[b] = rollout_rewards(s_np[b], f_np[b].transpose(1, 0, 2, 3), v_np[b].transpose(1, 0, 2),
                                                      cache.cols, int(rows[b]), cache.map(int(rows[b])), params)
    adv = truncated_advantages(torch.from_numpy(rewards).float(), torch.from_numpy(collided))
    stats = {"reward": float(rewards.mean()), "collided": float(collided.mean()), "adv_pos": float((adv > 0).float().mean())}
    for _ in range(cfg.inner_epochs):
        out = model(batch)
        mu, sigma = policy_heads(out, joint, cfg.base_sigma)
        sigma = sigma.clamp(min=cfg.sigma_floor)
        logp = gaussian_logp(samples, mu[:, :, None], sigma[:, :, None])
        rl = clipped_objective(logp, logp_old, adv, cfg.clip_eps)
        il, _ = caad_loss(out, batch, model.cfg) if cfg.il_weight > 0 else (torch.zeros(()), {})
        loss = rl + cfg.il_weight * il
        opt.zero_grad(set_to_none=True)
        loss.backward()
        torch.nn.utils.clip_grad_norm_(model.parameters(), cfg.grad_clip)
        opt.step()
        stats.update(rl_loss=float(rl.detach()), il_loss=float(il.detach()))
    return stats


def heldout_reward(model, x: dict, idx: np.ndarray, cache: RewardCache, params=None, batch_size: int = 64) -> dict:
    """The policy as it drives (the chosen mode's mean), scored with the reward against the logged
    futures, on held-out rows: mean reward, collision rate, and the plan ADE to the expert."""
    import torch

    from caad_sim.model.network import chosen_plan

    params = params or PDMParams()
    model.eval()
    rewards, coll, ade = [], [], []
    with torch.no_grad():
        for s in range(0, len(idx), batch_size):
            rows = idx[s : s + batch_size]
            b = {k: v[torch.from_numpy(rows)] for k, v in x.items()}
            plan = chosen_plan(model(b), model.cfg)["temporal"].double().numpy()
            fut, valid = b["agent_future"].double().numpy(), b["agent_future_mask"].numpy()
            ade.extend(np.linalg.norm(plan - b["gt_temporal"].double().numpy(), axis=-1).mean(-1).tolist())
            for j, i in enumerate(rows):
                r, c = rollout_rewards(plan[j][None, None], fut[j][None], valid[j][None], cache.cols, int(i),
                                       cache.map(int(i)), params)
                rewards.append(float(r[0, 0]))
                coll.append(bool(c[0, 0]))
    model.train()
    return {"reward": round(float(np.mean(rewards)), 5), "collision_rate": round(float(np.mean(coll)), 5),
            "plan_ade": round(float(np.mean(ade)), 4)}


def train_rl(data: list[str], init: str, out: str, cfg: RLConfig, progress: bool = True) -> dict:
    """GRPO post-training of `init` into `out`, held and written as `train` does."""
    from caad_sim.model import checkpoint as ckpt

    with ckpt.held_out_folder(out):
        return _train_rl(data, init, out, cfg, progress)


def _train_rl(data: list[str], init: str, out: str, cfg: RLConfig, progress: bool) -> dict:
    import torch

    from caad_sim.model import checkpoint as ckpt
    from caad_sim.train.data import load_dataset
    from caad_sim.train.imitation import _commit, build_tensors, split_routes

    t0 = time.perf_counter()
    model, start_cfg = ckpt.load(init)
    cols, routes, data_hash = load_dataset([Path(d) for d in data])
    # the routes the imitation checkpoint held out stay held out (its closed-loop selection ran on them)
    init_held = (start_cfg.provenance or {}).get("heldout_routes")
    held = np.isin(routes, init_held) if init_held else split_routes(routes, cfg.heldout_fraction, cfg.seed)
    x = build_tensors(cols, model.cfg)
    cache = RewardCache(cols)
    train_idx, held_idx = np.flatnonzero(~held), np.flatnonzero(held)
    rng = np.random.default_rng(cfg.seed)
    eval_idx = np.sort(rng.permutation(held_idx)[: cfg.eval_rows]) if len(held_idx) else np.sort(train_idx[: cfg.eval_rows])
    torch.set_num_threads(cfg.threads)
    torch.manual_seed(cfg.seed)
    gen = torch.Generator().manual_seed(cfg.seed)
    model.train()
    opt = torch.optim.AdamW(model.parameters(), lr=cfg.lr, weight_decay=0.0)
    history, evals = [], []
    first = heldout_reward(model, x, eval_idx, cache)
    evals.append({"step": 0, **first})
    best = (first["reward"], {k: v.detach().clone() for k, v in model.state_dict().items()}, 0)
    log.info(f"step 0: held-out reward {first['reward']:.4f}, collisions {first['collision_rate']:.3f}")
    with logs.progress(progress, total=cfg.steps, unit="step", desc="train rl (GRPO)") as bar:
        for step in range(1, cfg.steps + 1):
            rows = np.sort(rng.choice(train_idx, size=min(cfg.rows_per_step, len(train_idx)), replace=False))
            batch = {k: v[torch.from_numpy(rows)] for k, v in x.items()}
            stats = grpo_step(model, opt, batch, rows, cache, cfg, gen)
            history.append({"step": step, **{k: round(v, 5) for k, v in stats.items()}})
            if step % cfg.eval_every == 0 or step == cfg.steps:
                e = heldout_reward(model, x, eval_idx, cache)
                evals.append({"step": step, **e})
                log.info(f"step {step}: held-out reward {e['reward']:.4f}, collisions {e['collision_rate']:.3f}, "
                         f"plan ADE {e['plan_ade']:.3f} m")
                if e["reward"] > best[0]:
                    best = (e["reward"], {k: v.detach().clone() for k, v in model.state_dict().items()}, step)
            if bar:
                bar.set_postfix_str(f"reward {np.mean([h['reward'] for h in history[-20:]]):.3f}")
                bar.update(1)
    model.load_state_dict(best[1])
    folder = Path(out)
    chosen = next(e for e in evals if e["step"] == best[2])
    provenance = {
        "caad_sim": __version__, "commit": _commit(), "stage": "rl", "init": str(Path(init).name),
        "data": [str(Path(d).name) for d in data], "data_sha256": data_hash, "samples": int(len(train_idx)),
        "heldout_routes": sorted(set(routes[held].tolist())), "rl": cfg.model_dump(), "step_selected": best[2],
        "heldout_before": first, "heldout": chosen, "train_wall_s": round(time.perf_counter() - t0, 1),
        "imitation": start_cfg.provenance,
    }
    with staged_folder(folder, ckpt.CONFIG) as stage:
        ckpt.save(stage, model, provenance)
        write_json_atomic(stage / "rl_log.json", {"history": history, "evals": evals}, indent=1)
        _plot_rl(history, evals, stage / "reward_curve.png")
    report = (f"\ncheckpoint {folder} (GRPO step {best[2]} of {cfg.steps} from {Path(init).name}, "
              f"{provenance['train_wall_s']:.0f} s)\n  held-out reward {first['reward']:.4f} -> {chosen['reward']:.4f}, "
              f"collisions {first['collision_rate']:.3f} -> {chosen['collision_rate']:.3f}, plan ADE "
              f"{first['plan_ade']:.3f} -> {chosen['plan_ade']:.3f} m")
    return {"report": report, "provenance": provenance, "evals": evals, "history": history}


def _plot_rl(history: list[dict], evals: list[dict], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from caad_sim.train.imitation import save_figure

    fig, ax = plt.subplots(1, 2, figsize=(10, 3.6))
    steps = [h["step"] for h in history]
    r = np.array([h["reward"] for h in history])
    k = max(1, len(r) // 30)
    ax[0].plot(steps, r, lw=0.5, alpha=0.4, label="rollouts' mean reward")
    ax[0].plot(steps[k - 1:], np.convolve(r, np.ones(k) / k, mode="valid"), lw=1.5, label=f"mean of {k}")
    ax[0].set_xlabel("GRPO step")
    ax[1].plot([e["step"] for e in evals], [e["reward"] for e in evals], "o-", label="held-out reward (mean plan)")
    ax[1].plot([e["step"] for e in evals], [e["collision_rate"] for e in evals], "s-", label="held-out collision rate")
    ax[1].set_xlabel("GRPO step")
    save_figure(fig, ax, path)
