"""`caad-sim train`: imitation of the expert's plans with CaAD's joint losses.

Deterministic for a seed (fixed thread count, seeded generators for the split, the initial
weights and the batch order). The epoch kept is the one with the lowest plan ADE on held-out
routes of the training data (never an evaluation route)."""

from __future__ import annotations

import logging
import math
import subprocess
import time
from pathlib import Path

import numpy as np

from caad_sim import __version__, logs
from caad_sim.atomic import staged_folder, write_json_atomic
from caad_sim.core.errors import SpecError
from caad_sim.model.config import PRESETS, TrainConfig
from caad_sim.model.features import NORM, model_inputs
from caad_sim.scenario.validation import validated
from caad_sim.train.data import load_dataset, read_manifest

CHUNK = 4096  # rows per feature-building chunk (bounds the float64 temporaries)

log = logging.getLogger(__name__)


def load_train_config(ref: str) -> TrainConfig:
    """A preset name, or a YAML file of TrainConfig fields."""
    if ref in PRESETS:
        return TrainConfig.model_validate(PRESETS[ref])
    path = Path(ref)
    if path.suffix in (".yaml", ".yml") and path.is_file():
        from caad_sim.scenario.spec import load_yaml

        return validated(TrainConfig, load_yaml(path) or {}, path)
    raise SpecError("--config", "config", f"one of {', '.join(PRESETS)}, or a YAML file of training settings", ref)


def _commit() -> str | None:
    try:
        here = Path(__file__).resolve().parent
        sha = subprocess.run(["git", "rev-parse", "HEAD"], cwd=here, capture_output=True, text=True, timeout=5)
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=here,
                               capture_output=True, text=True, timeout=5)
        return sha.stdout.strip() + ("-dirty" if dirty.stdout.strip() else "") if sha.returncode == 0 else None
    except (OSError, subprocess.SubprocessError):
        return None


def build_tensors(cols: dict, cfg) -> dict:
    """Model inputs and labels for every row, as torch tensors."""
    import torch

    n = len(cols["step"])
    parts = [model_inputs({k: v[i : i + CHUNK] for k, v in cols.items()}, cfg) for i in range(0, n, CHUNK)]
    x = {k: torch.from_numpy(np.concatenate([p[k] for p in parts])) for k in parts[0]}
    A = cfg.max_agents
    x["gt_temporal"] = torch.from_numpy(cols["gt_temporal"].astype(np.float32))
    x["gt_spatial"] = torch.from_numpy(cols["gt_spatial"].astype(np.float32))
    x["agent_future"] = torch.from_numpy(cols["agent_future"][:, :A].astype(np.float32))
    x["agent_future_mask"] = torch.from_numpy(cols["agent_future_mask"][:, :A])
    return x


def _kmeans(feats: np.ndarray, k: int, seed: int, iters: int) -> np.ndarray:
    """k centres (k, F) of the rows of feats: k-means under L1, with a seeded k-means++ start."""
    rng = np.random.default_rng(seed)
    centres = [feats[rng.integers(len(feats))]]
    for _ in range(1, k):
        d = np.min([np.abs(feats - c).sum(-1) ** 2 for c in centres], axis=0)
        centres.append(feats[rng.choice(len(feats), p=d / d.sum())] if d.sum() > 0 else feats[rng.integers(len(feats))])
    c = np.array(centres)
    for _ in range(iters):
        label = np.abs(feats[:, None] - c[None]).sum(-1).argmin(-1)
        c = np.array([feats[label == j].mean(0) if np.any(label == j) else c[j] for j in range(k)])
    return c


def _progress(gt_temporal: np.ndarray) -> np.ndarray:
    pts = np.concatenate([np.zeros_like(gt_temporal[:, :1]), gt_temporal], 1)
    return np.cumsum(np.linalg.norm(np.diff(pts, axis=1), axis=-1), -1).astype(np.float64)


def fit_anchors(gt_temporal: np.ndarray, k: int, seed: int, iters: int = 30) -> np.ndarray:
    """k speed-profile anchors (k, T) as metres travelled at each 0.5 s (format 1): k-means of the
    expert's, sorted from the slowest to the fastest."""
    c = _kmeans(_progress(gt_temporal), k, seed, iters)
    return c[np.argsort(c[:, -1])].astype(np.float32)


def fit_speed_anchors(gt_temporal: np.ndarray, speed: np.ndarray, k: int, seed: int, iters: int = 30) -> np.ndarray:
    """k speed anchors (k, T) as accelerations over each 0.5 s, applied to the ego's own speed: a
    stop at FULL_BRAKE, and k-1 k-means centres of the expert's acceleration profiles, sorted from
    the hardest braking to the hardest acceleration. Relative to the speed, "brake to a stop" is
    a mode at every speed, where absolute progress profiles hold it only at the speeds it was seen."""
    from caad_sim.model.network import FULL_BRAKE, PLAN_DT

    seg = np.diff(np.concatenate([np.zeros((len(gt_temporal), 1)), _progress(gt_temporal)], 1), axis=1) / PLAN_DT
    accel = np.diff(np.concatenate([speed[:, None].astype(np.float64), seg], 1), axis=1) / PLAN_DT
    accel = np.clip(accel, -2 * FULL_BRAKE, 2 * FULL_BRAKE)  # a label's kink is not an anchor
    stop = np.full((1, accel.shape[1]), -FULL_BRAKE)
    if k == 1:
        return stop.astype(np.float32)
    c = _kmeans(accel, k - 1, seed, iters)
    return np.concatenate([stop, c[np.argsort(c.sum(-1))]]).astype(np.float32)


DEPART_SPEED, DEPART_GO_M = 1.0, 2.0  # m/s, m in 4 s: a standing ego the expert pulls away
BRAKE_SPEED, BRAKE_RATIO = 5.0, 0.5  # m/s, and the last 0.5 s below half the speed: a hard brake


def rare_rows(gt_temporal: np.ndarray, speed: np.ndarray) -> np.ndarray:
    """(N,) bool: rows whose label departs from a standstill or brakes hard from speed."""
    from caad_sim.model.network import PLAN_DT

    prog = _progress(gt_temporal)
    last_speed = (prog[:, -1] - prog[:, -2]) / PLAN_DT
    depart = (speed < DEPART_SPEED) & (prog[:, -1] > DEPART_GO_M)
    brake = (speed > BRAKE_SPEED) & (last_speed < BRAKE_RATIO * speed)
    return depart | brake


def split_routes(routes: np.ndarray, fraction: float, seed: int) -> np.ndarray:
    """A boolean mask of the held-out rows: whole routes, drawn with the training seed."""
    unique = np.array(sorted(set(routes.tolist())))
    n_held = int(round(fraction * len(unique))) if fraction > 0 else 0
    if fraction > 0 and len(unique) > 1:
        n_held = min(max(n_held, 1), len(unique) - 1)
    held = set(np.random.default_rng(seed).permutation(unique)[:n_held].tolist())
    return np.array([r in held for r in routes.tolist()], dtype=bool)


def open_loop_metrics(model, x: dict, idx, batch_size: int = 512) -> dict[str, float]:
    """Held-out errors: the chosen plan's ADE/FDE (m) against the expert's, how often its mode is the
    one closest to the expert's (mode accuracy), the agents' minADE/minFDE over K, and the loss."""
    import torch

    from caad_sim.model.losses import caad_loss
    from caad_sim.model.network import chosen_plan

    sums: dict[str, float] = {}
    n_rows = n_agents = 0.0
    model.eval()
    with torch.no_grad():
        for i in range(0, len(idx), batch_size):
            b = {k: v[idx[i : i + batch_size]] for k, v in x.items()}
            out = model(b)
            loss, _ = caad_loss(out, b, model.cfg)
            p = chosen_plan(out, model.cfg)
            err = torch.linalg.vector_norm(p["temporal"] - b["gt_temporal"], dim=-1)
            modes = out["joint_ego_mu"] if model.cfg.drive == "joint" else out["plan_temporal"]
            best = torch.linalg.vector_norm(modes - b["gt_temporal"][:, None], dim=-1).mean(-1).argmin(-1)
            fm = b["agent_future_mask"].float()
            has = b["agent_valid"] & (fm.sum(-1) > 0)
            d = torch.linalg.vector_norm(out["agent_traj"] - b["agent_future"][:, :, None], dim=-1) * fm[:, :, None]
            ade = (d.sum(-1) / fm.sum(-1).clamp(min=1)[:, :, None]).amin(-1)
            last = (fm.cumsum(-1) == fm.sum(-1, keepdim=True)) & (fm > 0)
            fde = (d * last[:, :, None]).sum(-1).amin(-1)
            n = len(err)
            for k, v in (("loss", float(loss) * n), ("plan_ade", float(err.mean(-1).sum())),
                         ("plan_fde", float(err[:, -1].sum())), ("mode_accuracy", float((p["mode"] == best).sum())),
                         ("agent_min_ade", float((ade * has).sum())), ("agent_min_fde", float((fde * has).sum()))):
                sums[k] = sums.get(k, 0.0) + v
            n_rows += n
            n_agents += float(has.sum())
    model.train()
    per_agent = ("agent_min_ade", "agent_min_fde")
    return {k: round(v / max(n_agents if k in per_agent else n_rows, 1.0), 4) for k, v in sums.items()}


def _plot(history: list[dict], evals: list[dict], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(1, 2, figsize=(10, 3.6))
    steps = [h["step"] for h in history]
    ax[0].plot(steps, [h["loss"] for h in history], lw=0.8, label="train loss")
    evals = [e for e in evals if "loss" in e]  # none when no route could be held out
    if evals:
        ax[0].plot([e["step"] for e in evals], [e["loss"] for e in evals], "o-", label="held-out loss")
        ax[1].plot([e["epoch"] for e in evals], [e["plan_ade"] for e in evals], "o-", label="plan ADE (m)")
        ax[1].plot([e["epoch"] for e in evals], [e["plan_fde"] for e in evals], "s-", label="plan FDE (m)")
        ax[1].plot([e["epoch"] for e in evals], [e["agent_min_ade"] for e in evals], "^-", label="agent minADE (m)")
    ax[0].set_xlabel("optimiser step")
    ax[0].set_yscale("log")
    ax[1].set_xlabel("epoch")
    ax[1].set_title("held-out routes")
    save_figure(fig, ax, path)


def save_figure(fig, axes, path: Path) -> None:
    """Legends and grids on every panel, then the PNG."""
    import matplotlib.pyplot as plt

    for a in axes:
        a.legend(fontsize=8)
        a.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _rerun(history: list[dict], evals: list[dict], path: Path, recording_id: str) -> None:
    import rerun as rr

    rec = rr.RecordingStream("caad-sim-train", recording_id=recording_id, send_properties=False)
    rec.save(str(path))
    for h in history:
        rec.set_time("step", sequence=h["step"])
        rec.log("train/loss", rr.Scalars(h["loss"]))
        rec.log("train/lr", rr.Scalars(h["lr"]))
    for e in (e for e in evals if "loss" in e):  # none when no route could be held out
        rec.set_time("step", sequence=e["step"])
        for k in ("loss", "plan_ade", "plan_fde", "mode_accuracy", "agent_min_ade"):
            rec.log(f"heldout/{k}", rr.Scalars(e[k]))
    rec.disconnect()


def train(data: list[str], config: str, out: str, *, progress: bool = True, seed: int | None = None,
          epochs: int | None = None, init: str | None = None) -> dict:
    """Imitation training into the checkpoint folder `out`, held by this trainer alone (a lock) and
    written at the end as a whole: a killed trainer leaves no loadable half checkpoint."""
    from caad_sim.model import checkpoint as ckpt

    with ckpt.held_out_folder(out):
        return _train(data, config, out, progress=progress, seed=seed, epochs=epochs, init=init)


def _train(data: list[str], config: str, out: str, *, progress: bool, seed: int | None, epochs: int | None,
           init: str | None) -> dict:
    import torch

    from caad_sim.model import checkpoint as ckpt
    from caad_sim.model.losses import caad_loss
    from caad_sim.model.network import CaADPlanner

    cfg = load_train_config(config)
    cfg = cfg.model_copy(update={k: v for k, v in (("seed", seed), ("epochs", epochs)) if v is not None})
    t0 = time.perf_counter()
    cols, routes, data_hash = load_dataset([Path(d) for d in data])
    held = split_routes(routes, cfg.heldout_fraction, cfg.seed)
    x = build_tensors(cols, cfg.model)
    del cols
    train_idx, held_idx = np.flatnonzero(~held), np.flatnonzero(held)
    torch.set_num_threads(cfg.threads)
    torch.manual_seed(cfg.seed)
    model = CaADPlanner(cfg.model)
    gt = x["gt_temporal"][torch.from_numpy(train_idx)].numpy()
    speed = x["ego"][torch.from_numpy(train_idx), 0].numpy() * NORM["speed_mps"]
    for name, k in (("plan_anchors", cfg.model.ego_modes), ("joint_anchors", cfg.model.joint_modes if cfg.model.joint else 0)):
        if k:
            a = fit_anchors(gt, k, cfg.seed) if cfg.model.anchors == "progress" else fit_speed_anchors(gt, speed, k, cfg.seed)
            getattr(model, name).copy_(torch.from_numpy(a))
    if init:
        start, start_cfg = ckpt.load(init)
        if start_cfg.model != cfg.model:
            raise SpecError(Path(init) / ckpt.CONFIG, "model", "the same model settings as --config", start_cfg.model)
        model.load_state_dict(start.state_dict())
    model.train()
    opt = torch.optim.AdamW(model.parameters(), lr=cfg.lr, weight_decay=cfg.weight_decay)
    steps_per_epoch = max(1, math.ceil(len(train_idx) / cfg.batch_size))
    total = steps_per_epoch * cfg.epochs

    def lr_at(step: int) -> float:  # linear warm-up, then cosine to 5 %
        if step < cfg.warmup_steps:
            return (step + 1) / cfg.warmup_steps
        p = (step - cfg.warmup_steps) / max(1, total - cfg.warmup_steps)
        return 0.05 + 0.95 * 0.5 * (1.0 + math.cos(math.pi * min(p, 1.0)))

    sched = torch.optim.lr_scheduler.LambdaLR(opt, lr_at)
    gen = torch.Generator().manual_seed(cfg.seed)
    history, evals = [], []
    best: tuple[float, dict | None, int] = (math.inf, None, -1)
    step = 0
    train_t = torch.from_numpy(train_idx)
    rare = rare_rows(gt, speed)
    weights = torch.from_numpy(np.where(rare, cfg.oversample, 1.0))
    log.info(f"{int(rare.sum())} of {len(rare)} training rows depart or brake hard"
             + (f", drawn {cfg.oversample:g}x as often" if cfg.oversample > 1.0 else ""))
    with logs.progress(progress, total=total, unit="step", desc=f"train {config}") as bar:
        for epoch in range(cfg.epochs):
            if cfg.oversample > 1.0:
                order = train_t[torch.multinomial(weights, len(train_t), replacement=True, generator=gen)]
            else:
                order = train_t[torch.randperm(len(train_t), generator=gen)]
            running = []
            for i in range(steps_per_epoch):
                b = {k: v[order[i * cfg.batch_size : (i + 1) * cfg.batch_size]] for k, v in x.items()}
                loss, parts = caad_loss(model(b), b, cfg.model)
                opt.zero_grad(set_to_none=True)
                loss.backward()
                torch.nn.utils.clip_grad_norm_(model.parameters(), cfg.grad_clip)
                opt.step()
                sched.step()
                running.append(float(loss.detach()))
                if step % 10 == 0:
                    history.append({"step": step, "loss": round(float(np.mean(running[-10:])), 5),
                                    "lr": sched.get_last_lr()[0], **{k: round(v, 5) for k, v in parts.items()}})
                step += 1
                if bar:
                    bar.set_postfix_str(f"epoch {epoch + 1}/{cfg.epochs} loss {np.mean(running[-20:]):.3f}")
                    bar.update(1)
            m = open_loop_metrics(model, x, held_idx) if len(held_idx) else {}
            m.update(epoch=epoch + 1, step=step, train_loss=round(float(np.mean(running)), 5))
            evals.append(m)
            msg = f"epoch {epoch + 1}: train loss {m['train_loss']:.4f}" + (
                f", held-out loss {m['loss']:.4f}, plan ADE {m['plan_ade']:.3f} m, FDE {m['plan_fde']:.3f} m, "
                f"mode acc {m['mode_accuracy']:.3f}, agent minADE {m['agent_min_ade']:.3f} m" if len(held_idx) else "")
            log.info(msg)
            key = m.get("plan_ade", m["train_loss"])
            if key < best[0]:
                best = (key, {k: v.detach().clone() for k, v in model.state_dict().items()}, epoch + 1)
    assert best[1] is not None  # at least one epoch ran
    model.load_state_dict(best[1])
    folder = Path(out)
    chosen = next(e for e in evals if e["epoch"] == best[2])
    provenance = {
        "caad_sim": __version__, "commit": _commit(), "data": [str(Path(d).name) for d in data],
        "data_sha256": data_hash, "route_set": "+".join(sorted({read_manifest(d)["route_set"] for d in data})),
        "samples": int(len(train_idx)), "rare_samples": int(rare.sum()),
        "heldout_samples": int(len(held_idx)), "heldout_routes": sorted(set(routes[held].tolist())),
        "seed": cfg.seed, "threads": cfg.threads, "config": config, "train": cfg.model_dump(exclude={"model"}),
        "epoch_selected": best[2], "heldout": {k: v for k, v in chosen.items() if k not in ("epoch", "step")},
        "final_losses": history[-1] if history else {}, "init": str(Path(init).name) if init else None,
        "train_wall_s": round(time.perf_counter() - t0, 1),
    }
    with staged_folder(folder, ckpt.CONFIG) as stage:
        ckpt.save(stage, model, provenance)
        write_json_atomic(stage / "train_log.json", {"history": history, "evals": evals}, indent=1)
        _plot(history, evals, stage / "loss_curve.png")
        _rerun(history, evals, stage / "training.rrd", folder.name)
    report = (f"\ncheckpoint {folder} (epoch {best[2]} of {cfg.epochs}, {len(train_idx)} training samples, "
              f"{len(held_idx)} held-out, {provenance['train_wall_s']:.0f} s)")
    if len(held_idx):
        report += (f"\n  held-out plan ADE {chosen['plan_ade']:.3f} m, FDE {chosen['plan_fde']:.3f} m, mode accuracy "
                   f"{chosen['mode_accuracy']:.3f}, agent minADE {chosen['agent_min_ade']:.3f} m, minFDE "
                   f"{chosen['agent_min_fde']:.3f} m")
    return {"report": report, "provenance": provenance, "evals": evals, "history": history}
