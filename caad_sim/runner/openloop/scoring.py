"""Each logged frame scored: the policy plans once, its 4 s trajectory is tracked by caad-sim's
controller and bicycle model and scored with PDMS against the logged agents; the summary and
`caad-sim pdms` itself (`run_pdms`)."""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from caad_sim import ROUTE_TIMEOUT_S, STEP_S, logs
from caad_sim.atomic import write_json_atomic, write_text_atomic
from caad_sim.backends.registry import DEFAULT_ENGINE, engine
from caad_sim.core.errors import SpecError
from caad_sim.core.policy import (
    TEMPORAL_DT,
    TRAJECTORY_STEPS,
    Control,
    EpisodeInfo,
)
from caad_sim.geometry.frames import from_ego_frame
from caad_sim.metrics.pdms import EgoTrajectories, PDMParams, pdm_score
from caad_sim.runner.openloop.frames import EGO_STEPS, SUB_SCORES, RouteLog, ensure_logs
from caad_sim.runner.pool import supervised_map
from caad_sim.vehicle.bicycle import BicycleParams, BicycleState
from caad_sim.vehicle.tracker import track_trajectory

# ---------------------------------------------------------------------------------------------
# 2. scoring


def trajectory_of(plan) -> np.ndarray:
    """(8, 2) ego-frame positions at 0.5 s ... 4 s: the plan's `trajectory`, else its chosen
    mode when that runs 4 s (the expert's and CaAD's), else its temporal plan continued at its last
    velocity to 4 s."""
    if plan.trajectory is not None:
        traj = np.asarray(plan.trajectory, dtype=float)
    elif plan.modes is not None and plan.selected_mode is not None and np.asarray(plan.modes).shape[1] >= TRAJECTORY_STEPS:
        traj = np.asarray(plan.modes, dtype=float)[plan.selected_mode]
    else:
        traj = np.asarray(plan.temporal, dtype=float)
    if traj.ndim != 2 or traj.shape[1] != 2 or len(traj) < 1 or not np.all(np.isfinite(traj)):
        raise ValueError(f"the policy's trajectory has shape {traj.shape} (expected (8, 2), finite)")
    if len(traj) < TRAJECTORY_STEPS:
        prev = traj[-2] if len(traj) >= 2 else np.zeros(2)
        step = traj[-1] - prev
        traj = np.vstack([traj, traj[-1] + step * np.arange(1, TRAJECTORY_STEPS - len(traj) + 1)[:, None]])
    return traj[:TRAJECTORY_STEPS]


def track(traj_world: np.ndarray, start: BicycleState, params: BicycleParams) -> tuple[np.ndarray, ...]:
    """Drive a world-frame trajectory (9 points at 0.5 s, the start first) with the open-loop
    tracker on the bicycle model for EGO_STEPS steps; (x, y, yaw, speed, accel_lon, accel_lat) (41,)."""
    times = np.arange(len(traj_world)) * TEMPORAL_DT
    return tuple(track_trajectory(times, traj_world, start, EGO_STEPS, STEP_S, params))


def score_log(log: RouteLog, policy, params: PDMParams | None = None) -> dict[str, np.ndarray]:
    """Per frame: the policy's PDMS and sub-scores, paired with the expert's logged drive (EP's
    reference); the expert itself is scored on that drive."""
    params = params or PDMParams()
    bike = BicycleParams()
    m = log.pdm_map()
    ego = log.arrays["ego"]
    uses_log = getattr(policy, "privileged", False)
    if uses_log and getattr(policy, "name", "") != "expert":
        raise SpecError("--policy", "policy", "a policy that plans from the Observation (a privileged policy other "
                        "than the expert has no logged plans to score)", getattr(policy, "name", policy))
    if not uses_log:
        policy.reset(EpisodeInfo(log.route_id, log.scenario_type, 0))
    rows: dict[str, list] = {k: [] for k in SUB_SCORES}
    for i, t in enumerate(log.steps):
        x, y, yaw, v, acc, _, _, steer = ego[t]
        logged = tuple(ego[t : t + EGO_STEPS + 1, j] for j in range(6))  # the expert's own next 4 s, as driven
        sims = [logged]
        if not uses_log:
            out = policy.act(log.observation(i), None)
            plan = out.plan if isinstance(out, Control) else out
            if plan is None:
                raise SpecError("--policy", "plan", "a Plan, or a Control with its plan (pdms scores a trajectory)",
                                "a Control without a plan")
            traj = np.vstack([[x, y], from_ego_frame(trajectory_of(plan), x, y, yaw)])
            sims.append(track(traj, BicycleState(x, y, yaw, v, steer, acc), bike))
        x_, y_, yaw_, v_, lon_, lat_ = (np.stack([s[j] for s in sims]) for j in range(6))
        res = pdm_score(EgoTrajectories(x_, y_, yaw_, v_, lon_, lat_, length=bike.length, width=bike.width, rear_to_centre=bike.rear_to_centre),
                        log.agents(i), m, params)
        for k in SUB_SCORES:
            rows[k].append(float(getattr(res, k)[-1]))  # the policy's (the expert's own when it is scored)
    return {k: np.array(v) for k, v in rows.items()}


_POLICY = None


def _score_worker(path: str, policy_ref: str, checkpoint: str | None) -> dict:
    global _POLICY
    from caad_sim.runner.policy_process import build_policy

    if _POLICY is None:  # a policy caad-sim does not ship plans in a process of its own, apart from the scorer
        _POLICY = build_policy(policy_ref, checkpoint)
    log = RouteLog.load(Path(path))
    scores = score_log(log, _POLICY)
    return {"route_id": log.route_id, "scenario_type": log.scenario_type, **{k: v.tolist() for k, v in scores.items()}}


def summarise(per_route: list[dict]) -> dict:
    """Means over frames: overall and per scenario type, with the frame counts."""
    def mean(rows):
        n = sum(len(r["score"]) for r in rows)
        return {"frames": n, **{k: (sum(sum(r[k]) for r in rows) / n if n else float("nan")) for k in SUB_SCORES}}

    types = sorted({r["scenario_type"] for r in per_route})
    return {"overall": mean(per_route),
            "per_type": {t: mean([r for r in per_route if r["scenario_type"] == t]) for t in types}}


def format_table(summary: dict, title: str) -> str:
    head = "| | frames | PDMS | NC | DAC | DDC | EP | TTC | C |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|\n"

    def row(name, s):
        return f"| {name} | {s['frames']} | " + " | ".join(f"{100 * s[k]:.2f}" for k in SUB_SCORES) + " |\n"

    body = row("**all**", summary["overall"]) + "".join(row(t, s) for t, s in summary["per_type"].items())
    return f"# {title}\n\nNAVSIM v1.1 PDMS (x 100), mean over frames; DDC is reported with weight 0.\n\n{head}{body}"


def default_paths(route_set_name: str, policy_ref: str, seed: int) -> tuple[Path, Path]:
    """Where `caad-sim pdms` writes its results and keeps its logged frames by default."""
    from caad_sim.runner.executor import policy_slug

    return (Path("results") / f"pdms_{route_set_name}_{policy_slug(policy_ref)}_seed{seed}",
            Path("results") / "pdms_frames" / f"{route_set_name}_seed{seed}")


def run_pdms(route_set, policy_ref: str, out: Path, frames: Path, checkpoint: str | None = None, jobs: int = 1,
             run_seed: int = 0, progress: bool = True, route_timeout: float | None = ROUTE_TIMEOUT_S) -> dict:
    from caad_sim.runner.executor import check_policy

    engine(DEFAULT_ENGINE).check()
    check_policy(policy_ref, checkpoint, route_timeout)  # bad input before any route runs, built in a worker
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise SpecError(out, "--out", f"a writable folder ({e.strerror})") from None
    t0 = time.perf_counter()
    manifest = ensure_logs(route_set, frames, run_seed, jobs, progress)
    files = [frames / manifest["routes"][e.id]["file"] for e in route_set.routes if e.id in manifest["routes"]]
    per_route = []
    with logs.progress(progress, total=len(files), unit="route", desc=f"pdms {policy_ref}") as bar:
        def on_result(path, res, err):
            if err is not None:  # the policy crashed, hung or killed its worker: that route's frames score 0
                log_info = manifest["routes"][Path(path).stem]
                res = {"route_id": Path(path).stem, "scenario_type": log_info["scenario_type"], "failure": str(err),
                       **{k: [0.0] * log_info["frames"] for k in SUB_SCORES}}
            per_route.append(res)
            if bar:
                bar.update(1)

        supervised_map(_score_worker, [str(f.resolve()) for f in files], (policy_ref, checkpoint), jobs, on_result,
                       timeout=route_timeout, name=lambda p: Path(p).stem)
    order = {e.id: i for i, e in enumerate(route_set.routes)}
    per_route.sort(key=lambda r: order[r["route_id"]])  # as the set lists them, whichever worker finished first
    summary = {"policy": policy_ref, "checkpoint": checkpoint, "route_set": route_set.name, "run_seed": run_seed,
               "frames_folder": str(frames), "routes_logged": len(files), "routes_failed": manifest["failed"],
               **summarise(per_route), "per_route": per_route, "wall_s": round(time.perf_counter() - t0, 1)}
    write_json_atomic(out / "pdms.json", summary, indent=1)
    write_text_atomic(out / "pdms.md", format_table(summary, f"{policy_ref} on {route_set.name}, open loop"))
    return summary
