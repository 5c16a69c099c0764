"""`caad-sim collect`: closed-loop runs on training routes that write Observations and their labels.

The privileged expert labels every sampled step with its own 4 s plan (the rollout it chose) and
path; the logged futures of the agents in each Observation slot, and of the ego, are added when
the route ends. Two things keep an imitation policy from drifting in closed loop:
- control noise (DART-style): short bursts of steering and acceleration offsets push the ego off
  the expert's line while the labels stay the expert's clean plan from the state it is in;
- DAgger (`--student CKPT`): the student drives and the expert labels the states it reaches."""

from __future__ import annotations

import json
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from caad_sim import ROUTE_TIMEOUT_S, __version__, logs
from caad_sim.atomic import FolderLock, file_hash, write_manifest
from caad_sim.backends.registry import DEFAULT_ENGINE, engine, make_backend
from caad_sim.core.errors import SpecError
from caad_sim.core.observation import MAX_AGENTS
from caad_sim.core.policy import Control, EpisodeInfo, Plan
from caad_sim.geometry.frames import to_ego_frame
from caad_sim.model.config import FUTURE_STEPS
from caad_sim.model.features import OBS_FIELDS
from caad_sim.runner.pool import supervised_map
from caad_sim.runner.signals import deferred_signals
from caad_sim.train.data import DATA_VERSION, read_manifest, write_table

FUTURE_STRIDE = 5  # steps between future labels: 0.5 s
DEPART_ACCEL = 0.3  # m/s^2: the expert's command that counts as pulling away


@dataclass(frozen=True)
class CollectSettings:
    stride: int = 2  # sample every 2nd step (5 Hz)
    noise: bool = True
    noise_rate: float = 0.012  # chance per step that a burst starts (about one every 8 s)
    burst_steps: tuple[int, int] = (5, 15)
    steer_offset: float = 0.12  # rad, the largest steering offset of a burst
    accel_sigma: float = 1.2  # m/s^2
    # Departures: a standing ego whose expert pulls away is held back for a burst now and then, so
    # the data has many "standing, and the plan says go" rows (without them the model stays put)
    hold_rate: float = 0.05  # chance per departing step that a hold starts
    hold_decel: float = 4.0  # m/s^2 taken off the expert's acceleration while held
    student: str | None = None  # a checkpoint folder: DAgger, the student drives
    run_seed: int = 0
    max_steps: int = 2000  # a student stuck at a line gives the same label again and again: cap it


_BACKEND = None


class _Noise:
    """Short bursts of control offsets, drawn from the episode's own generator."""

    def __init__(self, s: CollectSettings, seed: int):
        self.s, self.rng, self.left, self.offset = s, np.random.default_rng(seed), 0, (0.0, 0.0)

    def __call__(self, speed: float, departing: bool) -> tuple[float, float] | None:
        if self.left == 0 and speed > 1.0 and self.rng.random() < self.s.noise_rate:
            self.left = int(self.rng.integers(self.s.burst_steps[0], self.s.burst_steps[1] + 1))
            self.offset = (float(self.rng.normal(0.0, self.s.accel_sigma)),
                           float(self.rng.uniform(-self.s.steer_offset, self.s.steer_offset)))
        elif self.left == 0 and speed <= 1.0 and departing and self.rng.random() < self.s.hold_rate:
            self.left = int(self.rng.integers(self.s.burst_steps[0], self.s.burst_steps[1] + 1))
            self.offset = (-self.s.hold_decel, 0.0)
        if self.left == 0:
            return None
        self.left -= 1
        return self.offset


def collect_route(entry, out_dir: str, settings: CollectSettings) -> dict:
    """One route: drive it, label it, write <out_dir>/<route id>.parquet. Returns its manifest entry."""
    global _BACKEND
    from caad_sim.policies.expert import ExpertPolicy
    from caad_sim.runner.episode import Episode

    if _BACKEND is None:
        _BACKEND = make_backend(DEFAULT_ENGINE)
    t0 = time.perf_counter()
    episode = Episode(entry, _BACKEND, settings.run_seed, max_steps=settings.max_steps)
    obs = episode.start()
    if episode.done:
        return {"route_id": entry.id, "rows": 0, "error": episode.error or "the engine did not start"}
    expert = ExpertPolicy()
    info = EpisodeInfo(entry.id, entry.scenario_type, episode.seed)
    expert.reset(info)
    student = None
    if settings.student:
        from caad_sim.model.policy import CaADPolicy

        student = CaADPolicy(settings.student)
        student.reset(info)
    noise = _Noise(settings, episode.seed) if settings.noise and student is None else None
    rows: list[dict] = []
    poses, agents_at = [], []  # per step: ego (x, y, yaw); {agent id: (x, y)}
    while not episode.done:
        scene = episode.scene
        poses.append((scene.ego.x, scene.ego.y, scene.ego.yaw))
        agents_at.append({aid: (float(x), float(y)) for aid, x, y in zip(scene.agents.ids, scene.agents.x, scene.agents.y)})
        label = expert.act(obs, episode.world())
        plan = label.plan if isinstance(label, Control) else label
        departing = isinstance(label, Control) and label.accel > DEPART_ACCEL
        offset = noise(scene.ego.speed, departing) if noise else None
        if episode.step % settings.stride == 0 and plan is not None and plan.modes is not None \
                and plan.selected_mode is not None:
            modes = np.asarray(plan.modes)
            row: dict[str, Any] = {f: np.asarray(getattr(obs, f)) for f in OBS_FIELDS}
            row.update(gt_temporal=modes[plan.selected_mode][:FUTURE_STEPS],
                       gt_spatial=np.asarray(plan.spatial), step=episode.step, perturbed=offset is not None,
                       slot_ids=list(episode.obs_builder.slot_ids))
            rows.append(row)
        drive: Plan | Control
        if student is not None:
            drive = student.act(obs, None)
        elif offset is not None and isinstance(label, Control):
            drive = Control(label.accel + offset[0], label.steer + offset[1], label.plan)
        else:
            drive = label
        obs = episode.advance(drive)
    result = episode.result()
    n = len(rows)
    path = Path(out_dir) / f"{entry.id}.parquet"
    if n == 0:
        return {"route_id": entry.id, "rows": 0, "error": result.error or "no step was sampled"}
    cols = {f: np.stack([r[f] for r in rows]) for f in OBS_FIELDS + ("gt_temporal", "gt_spatial")}
    for f, a in cols.items():  # floats as float32, indices as int8: the Observation's values fit both
        cols[f] = a.astype(np.float32) if a.dtype.kind == "f" else a.astype(np.int8) if a.dtype.kind in "iu" else a
    cols["step"] = np.array([r["step"] for r in rows], dtype=np.int32)
    cols["perturbed"] = np.array([r["perturbed"] for r in rows], dtype=bool)
    fut = np.zeros((n, MAX_AGENTS, FUTURE_STEPS, 2), dtype=np.float32)
    fmask = np.zeros((n, MAX_AGENTS, FUTURE_STEPS), dtype=bool)
    ego_fut = np.zeros((n, FUTURE_STEPS, 2), dtype=np.float32)
    ego_mask = np.zeros((n, FUTURE_STEPS), dtype=bool)
    T = len(poses)
    for i, r in enumerate(rows):
        t = r["step"]
        x0, y0, yaw0 = poses[t]
        for k in range(FUTURE_STEPS):
            u = t + (k + 1) * FUTURE_STRIDE
            if u >= T:
                break
            ego_fut[i, k] = to_ego_frame(np.array(poses[u][:2]), x0, y0, yaw0)
            ego_mask[i, k] = True
            for j, aid in enumerate(r["slot_ids"]):
                p = agents_at[u].get(aid)
                if p is not None:
                    fut[i, j, k] = to_ego_frame(np.array(p), x0, y0, yaw0)
                    fmask[i, j, k] = True
    cols.update(agent_future=fut, agent_future_mask=fmask, ego_future=ego_fut, ego_future_mask=ego_mask)
    write_table(cols, path, {"route_id": entry.id, "scenario_type": entry.scenario_type})
    return {"route_id": entry.id, "rows": n, "file": path.name, "sha256": file_hash(path),
            "scenario_type": entry.scenario_type, "status": result.failure or "Completed",
            "route_completion": round(result.route_completion, 2), "wall_s": round(time.perf_counter() - t0, 2)}


def collect(route_set, out: str, settings: CollectSettings, jobs: int = 1, progress: bool = True,
            resume: bool = False, route_timeout: float | None = ROUTE_TIMEOUT_S) -> dict:
    """Every route of `route_set` (never an evaluation route set), `jobs` processes at a time."""
    if route_set.name in ("mini54", "bench220", "smoke"):
        raise SpecError(route_set.path, "--routes", "a training route set (collecting on evaluation routes "
                        "would tune on them)", route_set.name)
    folder = Path(out)
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise SpecError(folder, "--out", f"a writable folder ({e.strerror})") from None
    engine(DEFAULT_ENGINE).check()
    with FolderLock(folder / ".lock", "data folder"):  # two collectors on one folder would replace each other's files
        return _collect(route_set, folder, settings, jobs, progress, resume, route_timeout)


def _collect(route_set, folder: Path, settings: CollectSettings, jobs: int, progress: bool, resume: bool,
             route_timeout: float | None) -> dict:
    manifest = {"data_version": DATA_VERSION, "caad_sim": __version__, "route_set": route_set.name,
                # as JSON has them, so that a tuple setting compares equal to the list a manifest reads back
                "settings": json.loads(json.dumps(settings.__dict__)), "routes": {}, "failed": {}}
    if (folder / "manifest.json").exists():
        if not resume:
            raise SpecError(folder, "--out", "an empty data folder, or --resume to continue this one")
        old = read_manifest(folder)
        if old.get("settings") != manifest["settings"] or old.get("route_set") != route_set.name:
            raise SpecError(folder / "manifest.json", "settings", "the same settings to --resume", old.get("settings"))
        manifest["routes"] = old["routes"]
        manifest["wall_s"] = old.get("wall_s", 0.0)  # the collection's time so far; a resumed run adds its own
    todo = [e for e in route_set.routes if e.id not in manifest["routes"]]
    t0 = time.perf_counter()
    with logs.progress(progress, total=len(route_set.routes), initial=len(route_set.routes) - len(todo), unit="route",
                       desc=f"collect {route_set.name}" + (" (DAgger)" if settings.student else "")) as bar:
        def on_result(entry, info, err):
            if err is not None:
                info = {"route_id": entry.id, "rows": 0, "error": str(err)}
            if info.get("rows"):
                manifest["routes"][entry.id] = {k: v for k, v in info.items() if k != "route_id"}
            else:
                manifest["failed"][entry.id] = info.get("error", "")
            with deferred_signals():  # a SIGTERM now waits until the manifest names this route
                write_manifest(folder, manifest)
            if bar:
                bar.set_postfix_str(f"{entry.id} {info.get('rows', 0)} rows")
                bar.update(1)

        supervised_map(collect_route, todo, (str(folder.resolve()), settings), jobs, on_result, timeout=route_timeout,
                       name=lambda e: e.id)
    manifest["wall_s"] = round(manifest.get("wall_s", 0.0) + time.perf_counter() - t0, 1)
    manifest["rows"] = sum(v["rows"] for v in manifest["routes"].values())
    write_manifest(folder, manifest)
    return manifest
