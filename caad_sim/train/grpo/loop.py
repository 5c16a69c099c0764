"""The GRPO step on a batch, the held-out reward that selects a checkpoint, and the training loop
with its curves."""

from __future__ import annotations

import logging
import time
from pathlib import Path

import numpy as np

from caad_sim import __version__, logs
from caad_sim.atomic import staged_folder, write_json_atomic
from caad_sim.core.errors import SpecError
from caad_sim.metrics.pdms import PDMParams
from caad_sim.train.grpo.config import STEPS_05, RLConfig
from caad_sim.train.grpo.objective import clipped_objective, correlated_logp, time_correlation, truncated_advantages
from caad_sim.train.grpo.reward import RewardCache, mode_futures, rollout_rewards

# ---------------------------------------------------------------------------------------------
# the loop

log = logging.getLogger(__name__)


def policy_heads(out: dict, joint: bool, base_sigma: float):
    """(mu, sigma) of the ego's Gaussian per mode (B, M, 8, 2) and the mode logits (B, M) of the
    head that drives."""
    import torch

    if joint:
        return out["joint_ego_mu"], out["joint_ego_log_sigma"].exp(), out["joint_ego_logits"]
    mu = out["plan_temporal"]
    return mu, torch.full_like(mu, base_sigma), out["plan_logits"]


def of_modes(x, modes):
    """A per-mode head x (B, M, ...) at each sample's mode (B, G) -> (B, G, ...)."""
    import torch

    return torch.take_along_dim(x, modes.reshape(modes.shape + (1,) * (x.dim() - 2)), 1)


def policy_logp(samples, modes, mu, sigma, logits, chol_inv):
    """log pi(mode, trajectory) of samples (B, G, 8, 2) of modes (B, G): the mode's probability
    under the classifier, times the trajectory's density around that mode's mu."""
    import torch

    return (torch.log_softmax(logits, -1).gather(1, modes)
            + correlated_logp(samples, of_modes(mu, modes), of_modes(sigma, modes), chol_inv))


def grpo_step(model, opt, batch: dict, rows: np.ndarray, cache: RewardCache, cfg: RLConfig, gen, params=None,
              reward_fn=None) -> dict[str, float]:
    """One GRPO update on a batch. The policy is the driving head's mode choice and trajectory:
    for each row, G samples each draw a mode from the classifier, then a trajectory around that
    mode's mu with noise correlated over the horizon (`noise_corr_s`). They are scored, z-scored
    within the row's group and updated `inner_epochs` times, so the gradient reaches the classifier
    as well as the trajectories. `reward_fn(rollouts (G, 8, 2), modes (G,), b, out) -> (rewards,
    infractions)` replaces the reward (tests). Returns the batch's mean reward and the losses."""
    import torch

    from caad_sim.model.losses import caad_loss

    params = params or PDMParams()
    joint = model.cfg.drive == "joint"  # the head that drives is the one the policy gradient moves
    G = cfg.group_size
    chol, chol_inv = time_correlation(STEPS_05, 0.5, cfg.noise_corr_s)
    with torch.no_grad():
        out = model(batch)
        mu, sigma, logits = policy_heads(out, joint, cfg.base_sigma)
        sigma = sigma.clamp(min=cfg.sigma_floor)
        B = mu.shape[0]
        modes = torch.multinomial(logits.softmax(-1), G, replacement=True, generator=gen)  # (B, G)
        noise = torch.einsum("ts,bgsc->bgtc", chol, torch.randn((B, G) + tuple(mu.shape[2:]), generator=gen))
        samples = of_modes(mu, modes) + of_modes(sigma, modes) * noise  # (B, G, 8, 2)
        logp_old = policy_logp(samples, modes, mu, sigma, logits, chol_inv)
        fut, fvalid = mode_futures(out, batch, joint, cfg.futures)  # (B, A, M, 8, 2), (B, A, M, 8)
    rewards = np.zeros((B, G))
    infraction = np.zeros((B, G), dtype=bool)
    s_np, m_np = samples.double().numpy(), modes.numpy()
    f_np, v_np = fut.double().numpy(), fvalid.numpy()
    for b in range(B):
        if reward_fn is not None:
            rewards[b], infraction[b] = reward_fn(s_np[b], m_np[b], b, out)
        else:  # each sample against the futures of its own mode: a scene of its own
            r, c = rollout_rewards(s_np[b][:, None], f_np[b][:, m_np[b]].transpose(1, 0, 2, 3),
                                   v_np[b][:, m_np[b]].transpose(1, 0, 2), cache.cols, int(rows[b]),
                                   cache.map(int(rows[b])), params)
            rewards[b], infraction[b] = r[:, 0], c[:, 0]
    adv = truncated_advantages(torch.from_numpy(rewards).float(), torch.from_numpy(infraction))
    stats = {"reward": float(rewards.mean()), "collided": float(infraction.mean()), "adv_pos": float((adv > 0).float().mean())}
    for _ in range(cfg.inner_epochs):
        out = model(batch)
        mu, sigma, logits = policy_heads(out, joint, cfg.base_sigma)
        logp = policy_logp(samples, modes, mu, sigma.clamp(min=cfg.sigma_floor), logits, chol_inv)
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


def closed_loop_ds(model, folder: Path, route_set: str, route_ids: list[str], jobs: int) -> float:
    """The Driving Score of `model` run closed-loop (run seed 0) on held-out training routes: the
    model is written to `folder` as a checkpoint and driven as `--policy caad --checkpoint` drives
    it. The run's results stay in `folder/heldout`."""
    from caad_sim.model import checkpoint as ckpt
    from caad_sim.runner.executor import run_routes, selected_route_ids
    from caad_sim.scenario.spec import load_route_set

    ckpt.save(folder, model, {"stage": "rl-candidate"})
    routes = load_route_set(route_set)
    summary = run_routes(routes, "caad", str(folder / "heldout"), jobs=jobs, seed=0, resume=True, progress=False,
                         route_ids=selected_route_ids(routes, route_ids, None, None), checkpoint=str(folder))
    return round(float(summary["driving_score"]), 4)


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
    held_routes = sorted(set(routes[held].tolist()))
    if cfg.select == "closed-loop" and not held_routes:
        raise SpecError("--rl-config", "select", "'reward' when the data hold no held-out route to drive", "closed-loop")

    def evaluate(step: int) -> dict:
        e = {"step": step, **heldout_reward(model, x, eval_idx, cache)}
        if cfg.select == "closed-loop":  # inside --out, beside the checkpoint it chooses
            e["heldout_ds"] = closed_loop_ds(model, Path(out) / "selection" / f"step_{step}", cfg.select_routes,
                                             held_routes, cfg.select_jobs)
        return e

    def merit(e: dict) -> tuple:
        return (e["heldout_ds"], e["reward"]) if cfg.select == "closed-loop" else (e["reward"],)

    first = evaluate(0)
    evals.append(first)
    best = (merit(first), {k: v.detach().clone() for k, v in model.state_dict().items()}, 0)
    log.info(f"step 0: held-out reward {first['reward']:.4f}, collisions {first['collision_rate']:.3f}"
             + (f", DS {first['heldout_ds']:.2f}" if "heldout_ds" in first else ""))
    n_steps = cfg.steps if cfg.epochs is None else max(1, int(np.ceil(cfg.epochs * len(train_idx) / cfg.rows_per_step)))
    with logs.progress(progress, total=n_steps, unit="step", desc="train rl (GRPO)") as bar:
        for step in range(1, n_steps + 1):
            rows = np.sort(rng.choice(train_idx, size=min(cfg.rows_per_step, len(train_idx)), replace=False))
            batch = {k: v[torch.from_numpy(rows)] for k, v in x.items()}
            stats = grpo_step(model, opt, batch, rows, cache, cfg, gen)
            history.append({"step": step, **{k: round(v, 5) for k, v in stats.items()}})
            if step % cfg.eval_every == 0 or step == n_steps:
                e = evaluate(step)
                evals.append(e)
                log.info(f"step {step}: held-out reward {e['reward']:.4f}, collisions {e['collision_rate']:.3f}, "
                         f"plan ADE {e['plan_ade']:.3f} m" + (f", DS {e['heldout_ds']:.2f}" if "heldout_ds" in e else ""))
                if merit(e) > best[0]:
                    best = (merit(e), {k: v.detach().clone() for k, v in model.state_dict().items()}, step)
            if bar:
                bar.set_postfix_str(f"reward {np.mean([h['reward'] for h in history[-20:]]):.3f}")
                bar.update(1)
    model.load_state_dict(best[1])
    folder = Path(out)
    chosen = next(e for e in evals if e["step"] == best[2])
    provenance = {
        "caad_sim": __version__, "commit": _commit(), "stage": "rl", "init": str(Path(init).name),
        "data": [str(Path(d).name) for d in data], "data_sha256": data_hash, "samples": int(len(train_idx)),
        "heldout_routes": held_routes, "rl": cfg.model_dump(), "step_selected": best[2],
        "steps_run": n_steps, "epochs_run": round(n_steps * min(cfg.rows_per_step, len(train_idx)) / max(len(train_idx), 1), 4),
        "heldout_before": first, "heldout": chosen, "train_wall_s": round(time.perf_counter() - t0, 1),
        "imitation": start_cfg.provenance,
    }
    with staged_folder(folder, ckpt.CONFIG) as stage:
        ckpt.save(stage, model, provenance)
        write_json_atomic(stage / "rl_log.json", {"history": history, "evals": evals}, indent=1)
        _plot_rl(history, evals, stage / "reward_curve.png")
    report = (f"\ncheckpoint {folder} (GRPO step {best[2]} of {n_steps} from {Path(init).name}, "
              f"{provenance['train_wall_s']:.0f} s)\n  held-out reward {first['reward']:.4f} -> {chosen['reward']:.4f}, "
              f"collisions {first['collision_rate']:.3f} -> {chosen['collision_rate']:.3f}, plan ADE "
              f"{first['plan_ade']:.3f} -> {chosen['plan_ade']:.3f} m"
              + (f", closed-loop DS {first['heldout_ds']:.2f} -> {chosen['heldout_ds']:.2f}" if "heldout_ds" in chosen else ""))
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
