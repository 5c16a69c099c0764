"""Runs a route set: one simulation per worker process, results written as routes finish."""

from __future__ import annotations

import hashlib
import json
import logging
import math
import re
import time
from dataclasses import asdict, dataclass, fields, replace
from pathlib import Path
from typing import TYPE_CHECKING

from caad_sim import ROUTE_TIMEOUT_S, __version__, logs
from caad_sim.backends.registry import DEFAULT_ENGINE, engine, make_backend
from caad_sim.core.errors import SpecError, short
from caad_sim.metrics import events as ev
from caad_sim.metrics.record import build_record, record_name
from caad_sim.metrics.summary import route_comfort, summarize, summarize_reps
from caad_sim.runner.episode import Recording
from caad_sim.runner.policy_process import build_policy
from caad_sim.runner.pool import Outcome, WorkerPool, WorkerStop
from caad_sim.runner.results import RESULTS_FORMAT, ResultsFolder, summary_markdown
from caad_sim.runner.signals import deferred_signals
from caad_sim.scenario.abilities import abilities_of
from caad_sim.scenario.builder import check_entry
from caad_sim.scenario.spec import RouteEntry, RouteSet, load_scenario
from caad_sim.vehicle.controller import CONTROLLERS, DEFAULT_CONTROLLER

if TYPE_CHECKING:
    from caad_sim.runner.ray_pool import RayPool

log = logging.getLogger(__name__)

_BACKEND = None  # one simulation per worker process, reused across its routes
# Each Rerun RecordingStream leaves two threads and a few MB behind when closed (rerun-io/rerun#2116),
# so with --rerun a worker process is replaced after this many routes: memory and threads stay flat.
ROUTES_PER_RECORDING_WORKER = 6


def playable(backend: str, entries: list[RouteEntry]) -> tuple[list[RouteEntry], dict[str, str]]:
    """The entries `backend` plays, and {route id: why not} for the others."""
    eng = engine(backend)
    why = {e.id: eng.refusal(e.scenario_type) for e in entries}
    return [e for e in entries if not why[e.id]], {rid: w for rid, w in why.items() if w}


@dataclass(frozen=True)
class RouteRun:
    """One repetition of one route: the unit of work a worker runs. Repetition k plays traffic seed
    `--seed` + k, so rep 0 of a multi-rep run is the single run with the same seed."""
    entry: RouteEntry
    rep: int = 0

    @property
    def id(self) -> str:
        return self.entry.id if self.rep == 0 else f"{self.entry.id} rep {self.rep}"

    @property
    def name(self) -> str:
        return record_name(self.entry.id, self.rep)


def run_route(task: RouteRun, policy_name: str, backend_name: str, seed: int, options: dict | None = None) -> dict:
    """Worker entry point: one route repetition, returned as plain data."""
    global _BACKEND
    from caad_sim.runner.episode import run_episode

    entry = task.entry
    if _BACKEND is None or _BACKEND.name != backend_name:
        _BACKEND = make_backend(backend_name)
    try:
        policy = build_policy(policy_name, (options or {}).get("checkpoint"))
    except SpecError:
        raise
    except Exception as e:  # the constructor is policy code: its failure is the agent's
        return _failure_payload(entry, ev.AGENT_SETUP_FAILED, f"{type(e).__name__}: {e}")
    recorder = None
    if options and options.get("rerun_dir"):
        recorder = options["recorder"](Path(options["rerun_dir"]), entry.id, task.rep)
    try:
        result = run_episode(entry, policy, _BACKEND, run_seed=seed + task.rep, observer=recorder,
                             controller=(options or {}).get("controller", DEFAULT_CONTROLLER))
    finally:
        if recorder:  # a complete file even when something outside the episode loop raised
            recorder.close()
    # plain data: the events go as dicts and are rebuilt in the main process. The other fields are
    # plain already; asdict's deep copy of a long route's metric_info cost about 0.1 s a route
    payload = {f.name: getattr(result, f.name) for f in fields(result)}
    payload["events"] = [asdict(e) for e in result.events]
    return payload


def _checked_payload(entry: RouteEntry, payload) -> tuple[dict, list[ev.Event]]:
    """A worker's payload and its events, or a crash payload when it is not one: a payload comes
    from the process policy code runs in, and a NaN ego state or a forged shape must not reach
    the results (nor break the summary and every later --resume)."""
    try:
        events = [ev.Event(**e) for e in payload["events"]]
        numbers = [payload[k] for k in ("route_completion", "route_length", "duration_game", "duration_system")]
        numbers += [v for e in events for v in (e.x, e.y, e.time, e.value, e.distance) if v is not None]
        if not all(isinstance(v, int | float) and math.isfinite(v) for v in numbers):
            raise ValueError("a number that is not finite (NaN or inf) in the route's result")
        if not (isinstance(payload["metric_info"], dict) and isinstance(payload["route_info"], dict)):
            raise ValueError("metric_info and route_info that are not objects")
        json.dumps([payload["metric_info"], payload["route_info"]], allow_nan=False)
        return payload, events
    except (KeyError, TypeError, ValueError) as e:
        crash = _failure_payload(entry, ev.SIMULATION_CRASHED, f"the worker's result was unusable ({short(str(e), 300)})")
        return crash, []


def _failure_payload(entry: RouteEntry, failure: str, message: str) -> dict:
    """A route that ended without an episode result: the worker died, hung, or raised outside it."""
    return {"route_completion": 0.0, "events": [], "failure": failure, "route_length": entry.length_m,
            "duration_game": 0.0, "duration_system": 0.0, "metric_info": {}, "error": short(message),
            "route_info": {"route_id": entry.id, "scenario_type": entry.scenario_type,
                           "abilities": abilities_of(entry.scenario_type), "route_points": max(int(entry.length_m), 1),
                           "first_junction_index": None, "events": []}}


def checkpoint_identity(checkpoint: str | None) -> dict | None:
    """What --resume compares of a checkpoint: its weights' and config's content, not its path, and
    the exported plan beside them (which runs in their place, to float rounding)."""
    if checkpoint is None:
        return None
    from caad_sim.atomic import file_hash
    from caad_sim.model.checkpoint import content_digest
    from caad_sim.model.export import PLAN_ONNX

    onnx = Path(checkpoint) / PLAN_ONNX
    return {"sha256": content_digest(checkpoint), "plan_onnx": file_hash(onnx) if onnx.is_file() else None}


def routes_digest(entries: list[RouteEntry]) -> str:
    """What --resume compares of the routes: each entry's content and its scenario file's, so a
    route file edited under the same name and ids cannot mix two definitions in one folder."""
    from caad_sim.scenario.spec import scenario_path

    digest = hashlib.sha256()
    for e in entries:
        digest.update(json.dumps({k: v for k, v in asdict(e).items() if k != "source"}, sort_keys=True).encode())
    for t in sorted({e.scenario_type for e in entries}):
        digest.update(scenario_path(t).read_bytes())
    return digest.hexdigest()


def save_name(task: RouteRun, stamp: str) -> str:
    e = task.entry
    return f"{task.name}_{e.town}_{e.scenario_name}_{e.weather_id}_{stamp}"


def on_roads(route_set: RouteSet, entries: list[RouteEntry], roads: str, backend: str) -> list[RouteEntry]:
    """The entries laid on `roads`: caad-sim's templates, or (`carla`) their towns' own nets, where
    every route must be in a town with a public map (one line naming the first that is not)."""
    from caad_sim.scenario.towns import ROAD_SOURCES, check_town_route

    if roads not in ROAD_SOURCES:
        raise SpecError("--roads", "roads", f"one of {', '.join(ROAD_SOURCES)}", roads)
    if roads == "template":
        return entries
    if backend != "sumo":
        raise SpecError("--roads", "roads", "--backend sumo with --roads carla (highway-env has no town roads)", backend)
    index = {e.id: i for i, e in enumerate(route_set.routes)}
    for e in entries:
        check_town_route(e, f"routes[{index[e.id]}]")
    return [replace(e, roads=roads) for e in entries]


def validate(route_set: RouteSet) -> None:
    """Fail before anything runs: every scenario file is valid, every route entry gives what its
    scenario reads."""
    specs = {}
    for i, entry in enumerate(route_set.routes):
        if entry.scenario_type not in specs:
            specs[entry.scenario_type] = load_scenario(entry.scenario_type, entry.source)
        check_entry(entry, specs[entry.scenario_type], f"routes[{i}]")


def build_policy_checked(policy_name: str, checkpoint: str | None) -> dict:
    """Worker side of `check_policy`: build the policy as a route would and read what the runner
    reads of it. Anything it raises, SystemExit and KeyboardInterrupt included, is bad input."""
    try:
        policy = build_policy(policy_name, checkpoint)  # one caad-sim does not ship: in a process of its own
        str(policy.name)
        privileged = bool(policy.privileged)
    except (SpecError, WorkerStop):
        raise
    except BaseException as e:  # noqa: BLE001 (policy code: whatever it raises is the policy's)
        raise SpecError("--policy", "policy", f"a policy that can be built and read (it raised "
                        f"{type(e).__name__}: {short(str(e))})", policy_name) from None
    return {"privileged": privileged}


def check_policy(policy_name: str, checkpoint: str | None, timeout: float | None,
                 pool: WorkerPool | None = None) -> dict:
    """Build the policy once before any route, in a supervised worker and never in this process
    (the one that writes the results): a constructor that exits, hangs past `timeout`, kills its
    process or ignores signals is bad input here, and nothing of it reaches the run. With `pool`,
    its worker stays for the routes; without, a one-worker pool is started and closed."""
    from caad_sim.policies.registry import check_reference

    check_reference(policy_name)  # a config file or an unknown name: refused here, before any process starts
    own = pool is None
    pool = pool or WorkerPool(None, jobs=1, route_timeout=timeout)
    try:
        o = pool.call(build_policy_checked, (policy_name, checkpoint), "the policy's constructor")
    except BaseException:
        pool.close()
        raise
    if own:
        pool.close()
    if o.timed_out:
        raise SpecError("--policy", "policy", f"a policy whose constructor returns within {o.timed_out:g} s "
                        "(--route-timeout)", policy_name)
    if o.died or o.error or o.garbled or not isinstance(o.payload, dict):
        raise SpecError("--policy", "policy", f"a policy whose constructor returns (its process ended: "
                        f"{o.died or short(o.error or o.garbled)})", policy_name)
    return o.payload


def policy_slug(policy: str) -> str:
    """A policy reference as a folder-name part (`my_pkg.planner:make` -> `my_pkg.planner-make`)."""
    return re.sub(r"[^A-Za-z0-9_.-]+", "-", policy).strip("-.") or "policy"


def default_out(route_set: str, policy: str, seed: int) -> Path:
    """Where a run goes without --out: results/<set>_<policy>_seed<S>."""
    return Path("results") / f"{route_set}_{policy_slug(policy)}_seed{seed}"


def selected_route_ids(route_set, route_ids, types: str | None, abilities: str | None) -> list[str] | None:
    """The route ids --route-ids, --types and --abilities leave of the set (all three must hold),
    or None when none is given. An unknown type or ability, or a selection that leaves nothing, is
    bad input naming the option."""
    from caad_sim.scenario.abilities import type_filter

    wanted = type_filter(types, abilities)
    if wanted is None:
        return route_ids
    keep = [e.id for e in route_set.routes if wanted(e.scenario_type) and (not route_ids or e.id in route_ids)]
    if not keep:
        raise SpecError(route_set.path, "--types/--abilities", "a selection that leaves at least one route of the set",
                        ",".join(x for x in (types, abilities) if x))
    return keep


def run_routes(route_set: RouteSet, policy_name: str, out: str, *, jobs: int = 1, seed: int = 0,  # noqa: C901
               backend: str = DEFAULT_ENGINE, resume: bool = False, route_ids: list[str] | None = None,
               progress: bool = True, rerun: Recording | None = None, route_timeout: float | None = ROUTE_TIMEOUT_S,
               checkpoint: str | None = None, reps: int = 1, executor: str = "local", address: str | None = None,
               controller: str = DEFAULT_CONTROLLER, roads: str = "template") -> dict:
    if controller not in CONTROLLERS:
        raise SpecError("--controller", "controller", f"one of {', '.join(CONTROLLERS)}", controller)
    entries = list(route_set.subset(route_ids).routes if route_ids else route_set.routes)
    validate(route_set)
    entries = on_roads(route_set, entries, roads, backend)
    entries, left_out = playable(backend, entries)  # an engine plays what it can; the rest is named
    if left_out:
        types = sorted({e.scenario_type for e in route_set.routes if e.id in left_out})
        log.info(f"--backend {backend} leaves out {len(left_out)} route(s) of {len(types)} type(s) it cannot play "
            f"({', '.join(types)}): {next(iter(left_out.values()))}")
    if not entries:
        raise SpecError(route_set.path, "scenario_type", f"at least one route of a type --backend {backend} plays")
    engine(backend).check()
    # the first worker checks the policy before the folder is touched, then stays for the routes
    local = None if executor == "ray" else WorkerPool(
        run_route, jobs=1, route_timeout=route_timeout, routes_per_worker=ROUTES_PER_RECORDING_WORKER if rerun else None)
    try:
        checked = check_policy(policy_name, checkpoint, route_timeout, local)
    except BaseException:
        if local:
            local.close()
        raise
    folder = ResultsFolder(out)
    run = {"caad_sim": __version__, "route_set": route_set.name, "route_set_file": route_set.path,
           "route_ids": [e.id for e in entries], "policy": policy_name, "privileged": checked["privileged"],
           "seed": seed, "backend": backend, **({"roads": roads} if roads != "template" else {}), "controller": controller,
           "controller_revision": CONTROLLERS[controller].revision, "checkpoint": checkpoint_identity(checkpoint), "reps": reps, "results_format": RESULTS_FORMAT,
           "routes_sha256": routes_digest(entries), "started": time.strftime("%m_%d_%H_%M_%S"), "left_out": left_out}
    try:
        run, records = folder.open(run, resume)  # takes the folder's lock; released by folder.close()
    except BaseException:
        if local:
            local.close()
        raise
    # the leaderboard's RouteIndexer order: every repetition of route i before route i+1
    tasks = [RouteRun(e, k) for e in entries for k in range(reps)]
    index_of = {t.name: i for i, t in enumerate(tasks)}
    done = {r["route_id"] for r in records}
    todo = [t for t in tasks if t.name not in done]
    total = len(tasks)
    infos = folder.load_route_info(records)  # the events' numbers, which the records keep as strings
    if records:
        log.info(f"resuming: {len(records)} of {total} routes already in {out}")

    def finish(task: RouteRun, payload: dict):
        name, entry = save_name(task, run["started"]), task.entry
        payload, events = _checked_payload(entry, payload)
        rec = build_record(
            index=index_of[task.name], route_id=entry.id, rep=task.rep, scenario_name=entry.scenario_name,
            weather_id=str(entry.weather_id), save_name=name, town=entry.town,
            route_completion=payload["route_completion"], events=events, failure=payload["failure"],
            route_length=payload["route_length"], duration_game=payload["duration_game"],
            duration_system=payload["duration_system"],
        )
        info = dict(payload["route_info"])
        if payload.get("error"):
            info["error"] = payload["error"]
        folder.write_route(name, payload["metric_info"], info)
        records.append(rec)
        infos[rec["route_id"]] = info
        folder.write_checkpoint(records, total, finished=len(records) == total, route_info=infos)
        return rec

    # absolute: policy code may chdir in its worker, and the recordings must still land in --out
    options = {"rerun_dir": str(folder.out.resolve()), "recorder": rerun.observer} if rerun else {}
    options["controller"] = controller
    if checkpoint is not None:
        options["checkpoint"] = str(Path(checkpoint).resolve())

    def on_outcome(o: Outcome) -> None:
        if o.payload is not None:
            payload = o.payload
        elif o.timed_out:
            payload = _failure_payload(o.task.entry, ev.AGENT_TIMED_OUT, f"the route ran past its wall-clock limit of "
                                       f"{o.timed_out:g} s (--route-timeout); its worker was stopped")
        elif o.died:
            payload = _failure_payload(o.task.entry, ev.SIMULATION_CRASHED, f"the worker process died twice ({o.died})")
        elif o.garbled:
            payload = _failure_payload(o.task.entry, ev.AGENT_CRASHED, f"{o.garbled}; its worker was stopped")
        else:
            payload = _failure_payload(o.task.entry, ev.SIMULATION_CRASHED, o.error)
        with deferred_signals():  # a SIGTERM or Ctrl-C now waits until the route's files are complete
            rec = finish(o.task, payload)
        if bar:
            bar.set_postfix_str(f"{o.task.id} {rec['status']} DS {rec['scores']['score_composed']:.1f}")
            bar.update(1)

    # with --rerun, a worker is replaced after a few routes (see ROUTES_PER_RECORDING_WORKER)
    pool: RayPool | WorkerPool  # both serve run()
    if local is None:
        from caad_sim.runner.ray_pool import RayPool, local_code

        pool = RayPool(run_route, address=address, jobs=min(jobs, max(1, len(todo))), route_timeout=route_timeout,
                       routes_per_worker=ROUTES_PER_RECORDING_WORKER if rerun else None, ship=local_code(policy_name))
    else:
        pool, local.jobs = local, min(jobs, max(1, len(todo)))
    try:
        with logs.progress(progress, total=total, initial=total - len(todo), unit="route",
                           desc=f"{route_set.name}/{policy_name}") as bar:
            pool.run(todo, (policy_name, backend, seed, options), on_outcome)
        if not records:
            folder.write_checkpoint(records, total, finished=True, route_info=infos)
        metrics = folder.load_metric_info(records)
        records.sort(key=lambda r: r["index"])
        comfort = route_comfort(metrics)
        summary = summarize(records, infos, metrics, total, comfort=comfort)
        for r in summary["per_route"]:  # a recording of an earlier --rerun run of the folder counts too
            if folder.inside(f"{r['route_id']}.rrd").exists():
                r["recording"] = f"{r['route_id']}.rrd"
        if reps > 1:
            summary["repetitions"] = summarize_reps(records, infos, comfort, reps, len(entries))
        folder.write_summary(summary, summary_markdown(summary, run))
        if rerun:
            files = {r["route_id"]: f"{r['route_id']}.rrd" for r in records}
            rerun.summary(summary, run, folder.out, {k: v for k, v in files.items() if folder.inside(v).exists()})
    finally:
        pool.close()
        folder.close()  # the lock goes last: another run may take the folder from here on
    return summary
