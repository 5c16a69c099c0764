"""The expert's logged drives: one npz per route, every FRAME_STRIDE steps the ego, the agents and
the map's polygons, logged once per route set and seed and reused by later calls."""

from __future__ import annotations

import json
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import shapely

from caad_sim import __version__, logs
from caad_sim.atomic import file_hash, replacing, write_manifest
from caad_sim.backends.registry import DEFAULT_ENGINE, make_backend
from caad_sim.core.errors import SpecError
from caad_sim.core.observation import OBSERVATION_VERSION, Observation
from caad_sim.core.policy import (
    EpisodeInfo,
)
from caad_sim.metrics.pdms import AgentFutures, PDMMap, map_parts
from caad_sim.model.features import OBS_FIELDS
from caad_sim.runner.pool import supervised_map
from caad_sim.runner.signals import deferred_signals

FRAMES_VERSION = 2  # 2: the Observations are of layout 2 (Observation v2)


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
