"""What a policy's own process costs: the same routes with `idm` in its worker (a shipped policy) and
with the same class named by reference (`caad_sim.policies.baselines:IDMPolicy`, which runs in a
process of its own, as every policy caad-sim does not ship), measured in one run.

The table gives each run's wall time, their ratio, the extra time per simulated step, and whether
the result files agree byte for byte (they must: the plan crosses the pipe as exact numbers).

    python benchmarks/policy_process.py [--routes smoke] [--jobs 1]
"""

from __future__ import annotations

import argparse
import json
import shutil
import tempfile
import time
from pathlib import Path

from caad_sim.runner.executor import run_routes
from caad_sim.scenario.spec import load_route_set

REMOTE_IDM = "caad_sim.policies.baselines:IDMPolicy"


def route_files(folder: Path) -> dict[str, bytes]:
    doc = json.loads((folder / "checkpoint.json").read_text())
    return {r["route_id"]: (folder / r["save_name"] / "metric_info.json").read_bytes() for r in doc["_checkpoint"]["records"]}


def steps(folder: Path) -> int:
    return sum(len(json.loads(b)) for b in route_files(folder).values())


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--routes", default="smoke")
    p.add_argument("--jobs", type=int, default=1)
    p.add_argument("--out", type=Path, help="also write the numbers as JSON here")
    args = p.parse_args(argv)
    route_set = load_route_set(args.routes)
    tmp = Path(tempfile.mkdtemp(prefix="caad-bench-policy-"))
    try:
        wall = {}
        for name, ref in (("in its worker", "idm"), ("own process", REMOTE_IDM)):
            t0 = time.perf_counter()
            run_routes(route_set, ref, str(tmp / ref.replace(":", "_")), jobs=args.jobs, progress=False)
            wall[name] = time.perf_counter() - t0
        local, remote = tmp / "idm", tmp / REMOTE_IDM.replace(":", "_")
        n = steps(local)
        same = route_files(local) == route_files(remote)
        row = {"routes": len(route_set.routes), "steps": n, "jobs": args.jobs,
               "wall_in_worker_s": round(wall["in its worker"], 2), "wall_own_process_s": round(wall["own process"], 2),
               "ratio": round(wall["own process"] / wall["in its worker"], 3),
               "extra_ms_per_step": round(1000 * (wall["own process"] - wall["in its worker"]) / max(n, 1) * args.jobs, 3),
               "byte_identical": same}
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print(f"{args.routes}, {row['routes']} routes, {n} steps, --jobs {args.jobs}")
    print("| idm in its worker (s) | idm in its own process (s) | ratio | extra per step (ms) | result bytes |")
    print("|---:|---:|---:|---:|---|")
    print(f"| {row['wall_in_worker_s']:.2f} | {row['wall_own_process_s']:.2f} | {row['ratio']:.3f} "
          f"| {row['extra_ms_per_step']:.3f} | {'identical' if same else 'DIFFER'} |")
    if args.out:
        args.out.write_text(json.dumps(row, indent=2) + "\n")
    return 0 if same else 1


if __name__ == "__main__":
    raise SystemExit(main())
