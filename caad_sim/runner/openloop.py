"""`caad-sim pdms`: NAVSIM-style open-loop evaluation on logged expert drives.

1. Logs (cached, reused): the privileged expert drives every route closed loop; every 0.5 s of
   its drive is a frame: the Observation a policy would get there, and the agents' logged tracks
   (non-reactive afterwards, as NAVSIM's log replay). One compressed .npz per route (no pickles)
   and a manifest.json with their hashes.
2. Scoring: at each frame the policy plans once; its 4 s trajectory is driven on the bicycle
   model by the open-loop tracker (vehicle/tracker.py, where NAVSIM runs an LQR) for 40 steps of
   0.1 s from the logged state, and scored with NAVSIM v1.1's PDMS against the logged agents, EP
   normalised within the pair [the expert's logged next 4 s, the policy's], as NAVSIM pairs each
   agent with PDM-Closed. The expert itself is scored on its logged drive, as NAVSIM scores the
   human log.
Scores are the mean over frames, overall and per scenario type (docs/pdms.md).
"""

from __future__ import annotations

import json
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import shapely

from caad_sim import ROUTE_TIMEOUT_S, STEP_S, __version__, logs
from caad_sim.atomic import file_hash, replacing, write_json_atomic, write_manifest, write_text_atomic
from caad_sim.backends.registry import DEFAULT_ENGINE, engine, make_backend
from caad_sim.core.errors import SpecError
from caad_sim.core.observation import OBSERVATION_VERSION, Observation
from caad_sim.core.policy import (
    TEMPORAL_DT,
    TRAJECTORY_STEPS,
    Control,
    EpisodeInfo,
)
from caad_sim.geometry.frames import from_ego_frame
from caad_sim.metrics.pdms import AgentFutures, EgoTrajectories, PDMMap, PDMParams, map_parts, pdm_score
from caad_sim.model.features import OBS_FIELDS
from caad_sim.runner.pool import supervised_map
from caad_sim.runner.signals import deferred_signals
from caad_sim.vehicle.bicycle import BicycleParams, BicycleState
from caad_sim.vehicle.tracker import track_trajectory

FRAMES_VERSION = 1
FRAME_STRIDE = 5  # steps of 0.1 s: a frame every 0.5 s of the expert's drive
EGO_STEPS = 40  # the policy's 4 s, simulated and scored
AGENT_STEPS = 50  # v1.1 logs the agents 1 s longer than the ego's horizon, for TTC
SUB_SCORES = ("score", "nc", "dac", "ddc", "ep", "ttc", "comfort")
MAP_KEYS = ("lanes", "drivable", "junctions")


# ---------------------------------------------------------------------------------------------
# 1. logs


def _wkb(geoms) -> tuple[np.ndarray, np.ndarray]:
    """Geometries as one uint8 buffer and offsets (npz without pickles)."""
    blobs = [shapely.to_wkb(g) for g in geoms]
    offsets = np.cumsum([0] + [len(b) for b in blobs]).astype(np.int64)
    return np.frombuffer(b"".join(blobs), dtype=np.uint8).copy(), offsets


def _from_wkb(buf: np.ndarray, offsets: np.ndarray) -> list:
    raw = buf.tobytes()
    return [shapely.from_wkb(raw[offsets[i]:offsets[i + 1]]) for i in range(len(offsets) - 1)]


def log_route(entry, run_seed: int, backend) -> dict[str, np.ndarray]:
    """Drive one route with the expert; its frames file as arrays."""
    from caad_sim.policies.expert import ExpertPolicy
    from caad_sim.runner.episode import Episode

    episode = Episode(entry, backend, run_seed)
    obs = episode.start()
    if episode.done:
        raise RuntimeError(episode.error or "the engine did not start")
    expert = ExpertPolicy()
    expert.reset(EpisodeInfo(entry.id, entry.scenario_type, episode.seed))
    ego_log, rows, frames = [], [], []
    while not episode.done:
        scene = episode.scene
        e = scene.ego
        ego_log.append((e.x, e.y, e.yaw, e.speed, e.acc_lon, e.acc_lat, e.yaw_rate, e.steer))
        a = scene.agents
        rows.append((a.ids.tolist(), np.stack([a.x, a.y, a.yaw, a.speed, a.length, a.width], -1), a.kind.tolist()))
        if episode.step % FRAME_STRIDE == 0:
            frames.append((episode.step, {f: np.asarray(getattr(obs, f)) for f in OBS_FIELDS}))
        obs = episode.advance(expert.act(obs, episode.world()))
    T = len(ego_log)
    frames = [f for f in frames if f[0] + AGENT_STEPS < T]  # frames with the whole 5 s logged after them
    ids = sorted({i for r in rows for i in r[0]})
    index = {i: k for k, i in enumerate(ids)}
    track = np.zeros((len(ids), T, 6), dtype=np.float64)
    present = np.zeros((len(ids), T), dtype=bool)
    kind = np.full(len(ids), "", dtype="<U16")
    for t, (aid, vals, kinds) in enumerate(rows):
        k = np.array([index[i] for i in aid], dtype=int)
        track[k, t] = vals
        present[k, t] = True
        kind[k] = kinds
    m = map_parts(episode.map, episode.route)
    lanes_buf, lanes_off = _wkb(m["lanes"])
    drv_buf, drv_off = _wkb([m["drivable"]])
    jn_buf, jn_off = _wkb(m["junctions"])
    out = {
        "route_id": np.array(entry.id), "scenario_type": np.array(entry.scenario_type),
        "frames_version": np.array(FRAMES_VERSION), "steps": np.array([f[0] for f in frames], dtype=np.int32),
        "ego": np.array(ego_log, dtype=np.float64),
        "agent_track": track, "agent_present": present, "agent_kind": kind,
        "lanes_wkb": lanes_buf, "lanes_off": lanes_off, "on_route": np.asarray(m["on_route"], dtype=bool),
        "drivable_wkb": drv_buf, "drivable_off": drv_off, "junctions_wkb": jn_buf, "junctions_off": jn_off,
        "centreline": np.asarray(m["centreline"], dtype=np.float64),
    }
    for f in OBS_FIELDS:
        v = np.stack([fr[1][f] for fr in frames]) if frames else np.zeros((0,))
        out[f"obs_{f}"] = v.astype(np.float32) if v.dtype.kind == "f" else v
    return out


@dataclass(frozen=True)
class RouteLog:
    arrays: dict

    @classmethod
    def load(cls, path: Path) -> RouteLog:
        try:
            with np.load(path, allow_pickle=False) as z:
                arrays = {k: z[k] for k in z.files}
        except Exception as e:
            raise SpecError(path, "<file>", f"a frames file written by `caad-sim pdms` ({type(e).__name__}: {e})") from None
        if int(arrays.get("frames_version", -1)) != FRAMES_VERSION:
            raise SpecError(path, "frames_version", str(FRAMES_VERSION), arrays.get("frames_version"))
        return cls(arrays)

    @property
    def route_id(self) -> str:
        return str(self.arrays["route_id"])

    @property
    def scenario_type(self) -> str:
        return str(self.arrays["scenario_type"])

    @property
    def steps(self) -> np.ndarray:
        return self.arrays["steps"]

    def pdm_map(self) -> PDMMap:
        a = self.arrays
        return PDMMap.from_polygons(_from_wkb(a["lanes_wkb"], a["lanes_off"]), a["on_route"],
                                    _from_wkb(a["drivable_wkb"], a["drivable_off"])[0],
                                    _from_wkb(a["junctions_wkb"], a["junctions_off"]), a["centreline"])

    def observation(self, i: int) -> Observation:
        a = self.arrays
        vals = {}
        for f in OBS_FIELDS:
            v = a[f"obs_{f}"][i]
            vals[f] = v.item() if v.ndim == 0 else v.astype(np.float64) if v.dtype.kind == "f" else v
        return Observation(version=OBSERVATION_VERSION, **vals)

    def agents(self, i: int) -> AgentFutures:
        """The agents logged at some step of frame i's 5 s, over those steps; an absent sample holds
        the agent's nearest logged place (it bounds the broad phase) and never collides."""
        a = self.arrays
        t0 = int(self.steps[i])
        window = slice(t0, t0 + AGENT_STEPS + 1)
        present = a["agent_present"][:, window]
        keep = present.any(axis=1)
        track, present = a["agent_track"][keep, window], present[keep]
        idx = np.where(present, np.arange(present.shape[1]), -1)
        fwd = np.maximum.accumulate(idx, axis=1)  # the last logged step so far
        first = present.argmax(axis=1)
        fill = np.where(fwd >= 0, fwd, first[:, None])
        track = np.take_along_axis(track, fill[..., None], axis=1)
        length, width = track[:, 0, 4], track[:, 0, 5]
        return AgentFutures(track[..., 0], track[..., 1], track[..., 2], track[..., 3], length, width,
                            a["agent_kind"][keep] != "static", present)


def _write_npz(arrays: dict, path: Path) -> None:
    with replacing(path) as tmp, open(tmp, "wb") as f:
        np.savez_compressed(f, **arrays)


_BACKEND = None


def _log_worker(entry, folder: str, run_seed: int) -> dict:
    global _BACKEND
    if _BACKEND is None:
        _BACKEND = make_backend(DEFAULT_ENGINE)
    t0 = time.perf_counter()
    arrays = log_route(entry, run_seed, _BACKEND)
    path = Path(folder) / f"{entry.id}.npz"
    _write_npz(arrays, path)
    return {"file": path.name, "sha256": file_hash(path), "frames": int(len(arrays["steps"])),
            "scenario_type": entry.scenario_type, "wall_s": round(time.perf_counter() - t0, 2)}


def ensure_logs(route_set, folder: Path, run_seed: int, jobs: int, progress: bool) -> dict:
    """The frames folder of `route_set`: the routes not yet logged are driven now."""
    folder.mkdir(parents=True, exist_ok=True)
    manifest = {"frames_version": FRAMES_VERSION, "caad_sim": __version__, "route_set": route_set.name,
                "run_seed": run_seed, "routes": {}, "failed": {}}
    if (folder / "manifest.json").exists():
        old = read_manifest_frames(folder)
        if (old.get("route_set"), old.get("run_seed"), old.get("caad_sim")) != (route_set.name, run_seed, __version__):
            raise SpecError(folder / "manifest.json", "route_set/run_seed/caad_sim",
                            f"{route_set.name}, seed {run_seed}, caad-sim {__version__} (another --frames folder)",
                            f"{old.get('route_set')}, seed {old.get('run_seed')}, caad-sim {old.get('caad_sim')}")
        manifest["routes"] = {k: v for k, v in old["routes"].items() if (folder / v["file"]).is_file()}
    todo = [e for e in route_set.routes if e.id not in manifest["routes"]]
    if not todo:
        return manifest
    with logs.progress(progress, total=len(route_set.routes), initial=len(route_set.routes) - len(todo), unit="route",
                       desc=f"log {route_set.name} (expert)") as bar:
        def on_result(entry, info, err):
            if err is None:
                manifest["routes"][entry.id] = info
            else:
                manifest["failed"][entry.id] = str(err)
            with deferred_signals():
                write_manifest(folder, manifest)
            if bar:
                bar.update(1)

        supervised_map(_log_worker, todo, (str(folder.resolve()), run_seed), jobs, on_result, name=lambda e: e.id)
    write_manifest(folder, manifest)
    return manifest


def read_manifest_frames(folder: Path) -> dict:
    path = folder / "manifest.json"
    try:
        m = json.loads(path.read_text())
    except (OSError, json.JSONDecodeError) as e:
        raise SpecError(path, "<file>", f"a frames manifest written by `caad-sim pdms` ({e})") from None
    if not isinstance(m, dict) or m.get("frames_version") != FRAMES_VERSION or not isinstance(m.get("routes"), dict):
        raise SpecError(path, "frames_version", str(FRAMES_VERSION), m.get("frames_version") if isinstance(m, dict) else m)
    return m


# ---------------------------------------------------------------------------------------------
# 2. scoring


def trajectory_of(plan) -> np.ndarray:
    """(8, 2) ego-frame positions at 0.5 s ... 4 s: the plan's `trajectory` extra, else its chosen
    mode when that runs 4 s (the expert's and CaAD's), else its temporal plan continued at its last
    velocity to 4 s."""
    ex = plan.extras
    if "trajectory" in ex:
        traj = np.asarray(ex["trajectory"], dtype=float)
    elif "modes" in ex and "selected_mode" in ex and np.asarray(ex["modes"]).shape[1] >= TRAJECTORY_STEPS:
        traj = np.asarray(ex["modes"], dtype=float)[int(ex["selected_mode"])]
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
    rows = {k: [] for k in SUB_SCORES}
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
        cols = [np.stack([s[j] for s in sims]) for j in range(6)]
        res = pdm_score(EgoTrajectories(*cols, length=bike.length, width=bike.width, rear_to_centre=bike.rear_to_centre),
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
