"""The local worker pool against Ray (`--executor ray`), 1 and 2 workers, measured in one run.

Each configuration runs the same routes with the same policy into a fresh folder; the table gives
wall time (Ray's start-up included), routes per second, the overhead per route over the local
pool with the same number of workers, and whether the result files agree byte for byte.

    python benchmarks/executors.py [--routes bench220] [--policy idm] [--one-per-type]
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


def result_bytes(folder: Path) -> dict:
    doc = json.loads((folder / "checkpoint.json").read_text())
    return {r["route_id"]: (folder / r["save_name"] / "metric_info.json").read_bytes() for r in doc["_checkpoint"]["records"]}


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--routes", default="bench220")
    p.add_argument("--policy", default="idm")
    p.add_argument("--one-per-type", action="store_true", help="only the first route of each scenario type")
    p.add_argument("--out", type=Path, help="also write the numbers as JSON here")
    args = p.parse_args(argv)
    route_set = load_route_set(args.routes)
    ids = None
    if args.one_per_type:
        seen = {}
        for e in route_set.routes:
            seen.setdefault(e.scenario_type, e.id)
        ids = list(seen.values())
    n = len(ids or route_set.routes)
    rows, files = [], {}
    tmp = Path(tempfile.mkdtemp(prefix="caad-exec-"))
    try:
        for jobs in (1, 2):
            for executor in ("local", "ray"):
                out = tmp / f"{executor}{jobs}"
                t = time.perf_counter()
                s = run_routes(route_set, args.policy, str(out), jobs=jobs, executor=executor, route_ids=ids,
                               progress=False)
                wall = time.perf_counter() - t
                files[(executor, jobs)] = result_bytes(out)
                rows.append({"executor": executor, "workers": jobs, "routes": n, "wall_s": round(wall, 1),
                             "routes_per_s": round(n / wall, 3), "driving_score": s["driving_score"]})
                print(f"{executor} x{jobs}: {wall:.1f} s", flush=True)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    local = {r["workers"]: r["wall_s"] for r in rows if r["executor"] == "local"}
    print(f"\n{n} routes of {args.routes}{' (one per type)' if args.one_per_type else ''}, policy {args.policy}\n")
    print("| executor | workers | wall (s) | routes/s | overhead per route vs local (s) | same bytes as local |")
    print("|---|---:|---:|---:|---:|---|")
    for r in rows:
        over = (r["wall_s"] - local[r["workers"]]) / n
        same = files[(r["executor"], r["workers"])] == files[("local", r["workers"])] == files[("local", 1)]
        r["overhead_per_route_s"], r["same_bytes"] = round(over, 3), same
        print(f"| {r['executor']} | {r['workers']} | {r['wall_s']:.1f} | {r['routes_per_s']:.3f} | {over:+.3f} | {same} |")
    if args.out:
        args.out.write_text(json.dumps(rows, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
