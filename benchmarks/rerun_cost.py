"""What `--rerun` costs, measured in one run against the same routes without it.

Part 1 (default): each route is run twice in this process, same seed, without and with a
RerunRecorder; the recorder's own calls are timed too. Reports the logging cost per step (the
recorder's time over the steps), the episode-time difference per step, and the file size per route.

Part 2 (--memory): a whole route set with `caad-sim run --jobs 2`, once without and once with
--rerun; the peak summed RSS of the process tree and the peak thread count of any worker,
sampled every 0.2 s.

    python benchmarks/rerun_cost.py --routes smoke --policy expert
    python benchmarks/rerun_cost.py --memory --routes mini54
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from caad_sim.backends.sumo import SumoBackend
from caad_sim.policies.registry import make_policy
from caad_sim.runner.episode import run_episode
from caad_sim.scenario.builder import build_scenario
from caad_sim.scenario.spec import load_route_set
from caad_sim.viz.recorder import RerunRecorder


def _timed(name):
    def call(self, *a, **k):
        t = time.perf_counter()
        try:
            return getattr(RerunRecorder, name)(self, *a, **k)
        finally:
            self.spent += time.perf_counter() - t
    return call


class TimedRecorder(RerunRecorder):
    """Accumulates the wall time spent inside the recorder's hooks."""

    spent = 0.0
    on_reset, on_step, on_plan, on_end = (_timed(n) for n in ("on_reset", "on_step", "on_plan", "on_end"))


def logging_cost(route_set: str, policy: str, route_ids: list[str] | None) -> dict:
    rs = load_route_set(route_set)
    entries = [e for e in rs.routes if not route_ids or e.id in route_ids]
    backend = SumoBackend()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        # the first recording of a process pays for importing rerun and building the blueprint
        state = backend.reset(build_scenario(entries[0]), 0)
        t = time.perf_counter()
        warm = RerunRecorder(Path(tmp) / "warm-up.rrd")
        warm.on_reset(entries[0], *state)
        warm.close()
        first_recording_s = time.perf_counter() - t
        for e in entries:
            t = time.perf_counter()
            plain = run_episode(e, make_policy(policy), backend)
            t_plain = time.perf_counter() - t
            rec = TimedRecorder(Path(tmp) / f"{e.id}.rrd")
            t = time.perf_counter()
            logged = run_episode(e, make_policy(policy), backend, observer=rec)
            t_rec = time.perf_counter() - t
            steps = len(logged.metric_info)
            assert steps == len(plain.metric_info), "the recorder changed the episode"
            rows.append({"route": e.id, "steps": steps, "ms_per_step_plain": 1e3 * t_plain / steps,
                         "ms_per_step_rerun": 1e3 * t_rec / steps, "recorder_ms_per_step": 1e3 * rec.spent / steps,
                         "file_kB": (Path(tmp) / f"{e.id}.rrd").stat().st_size / 1e3})
    steps = sum(r["steps"] for r in rows)
    total = {
        "routes": len(rows), "steps": steps, "first_recording_in_process_s": first_recording_s,
        "recorder_ms_per_step": sum(r["recorder_ms_per_step"] * r["steps"] for r in rows) / steps,
        "episode_ms_per_step_plain": sum(r["ms_per_step_plain"] * r["steps"] for r in rows) / steps,
        "episode_ms_per_step_rerun": sum(r["ms_per_step_rerun"] * r["steps"] for r in rows) / steps,
        "file_kB_per_route": sum(r["file_kB"] for r in rows) / len(rows),
        "file_kB_per_1000_steps": 1e3 * sum(r["file_kB"] for r in rows) / steps,
    }
    return {"per_route": rows, "total": total}


def peak_of_run(args: list[str]) -> dict:
    import psutil

    proc = subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    parent = psutil.Process(proc.pid)
    peak_rss, peak_threads, t0 = 0, 0, time.perf_counter()
    while proc.poll() is None:
        try:
            procs = [parent, *parent.children(recursive=True)]
            rss = sum(p.memory_info().rss for p in procs)
            threads = max((p.num_threads() for p in procs[1:]), default=0)
            peak_rss, peak_threads = max(peak_rss, rss), max(peak_threads, threads)
        except psutil.Error:
            pass
        time.sleep(0.2)
    return {"rc": proc.returncode, "wall_s": round(time.perf_counter() - t0, 1), "peak_rss_MB": round(peak_rss / 2**20, 1),
            "peak_worker_threads": peak_threads}


def memory(route_set: str, policy: str, jobs: int) -> dict:
    out = {}
    with tempfile.TemporaryDirectory() as tmp:
        for label, extra in (("without", []), ("with_rerun", ["--rerun"])):
            cmd = [sys.executable, "-m", "caad_sim.cli.main", "run", "--routes", route_set, "--policy", policy,
                   "--jobs", str(jobs), "--quiet", "--out", str(Path(tmp) / label), *extra]
            out[label] = peak_of_run(cmd)
        files = list((Path(tmp) / "with_rerun").glob("*.rrd"))
        out["rrd_files"], out["rrd_MB_total"] = len(files), round(sum(f.stat().st_size for f in files) / 1e6, 1)
    out["peak_rss_ratio"] = round(out["with_rerun"]["peak_rss_MB"] / out["without"]["peak_rss_MB"], 3)
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--routes", default="smoke")
    ap.add_argument("--policy", default="expert")
    ap.add_argument("--route-ids", nargs="*")
    ap.add_argument("--memory", action="store_true", help="part 2: peak memory of a whole run with and without --rerun")
    ap.add_argument("--jobs", type=int, default=2)
    args = ap.parse_args()
    if args.memory:
        print(json.dumps(memory(args.routes, args.policy, args.jobs), indent=2))
        return
    res = logging_cost(args.routes, args.policy, args.route_ids)
    for r in res["per_route"]:
        print(f"{r['route']:>6} {r['steps']:5d} steps  recorder {r['recorder_ms_per_step']:.3f} ms/step  "
              f"episode {r['ms_per_step_plain']:.2f} -> {r['ms_per_step_rerun']:.2f} ms/step  {r['file_kB']:.0f} kB")
    print(json.dumps(res["total"], indent=2))


if __name__ == "__main__":
    main()
