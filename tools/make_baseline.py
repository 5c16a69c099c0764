"""Keep a results folder as a gate baseline: the files `caad-sim compare --gate` reads, small enough
to commit (checkpoint.json, run.json without this machine's paths, summary.json and each route's
route_info.json; not the per-step metric_info.json).

    caad-sim run --routes smoke --policy expert --reps 2 --out /tmp/smoke_expert
    python tools/make_baseline.py /tmp/smoke_expert baselines/smoke_expert
"""

from __future__ import annotations

import argparse
import json
import shutil
import sys
from pathlib import Path


def keep(src: Path, dst: Path) -> int:
    from caad_sim.runner.gate import RunFolder

    RunFolder(src)  # refuses an unfinished or foreign folder before anything is copied
    if dst.exists():
        shutil.rmtree(dst)
    dst.mkdir(parents=True)
    run = json.loads((src / "run.json").read_text())
    run.pop("route_set_file", None)  # an absolute path of the machine that ran it
    (dst / "run.json").write_text(json.dumps(run, indent=2) + "\n")
    for name in ("checkpoint.json", "summary.json", "summary.md"):
        shutil.copyfile(src / name, dst / name)
    doc = json.loads((src / "checkpoint.json").read_text())
    for r in doc["_checkpoint"]["records"]:
        (dst / r["save_name"]).mkdir()
        shutil.copyfile(src / r["save_name"] / "route_info.json", dst / r["save_name"] / "route_info.json")
    return len(doc["_checkpoint"]["records"])


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("src", type=Path, help="a finished results folder")
    p.add_argument("dst", type=Path, help="the baseline folder to (re)write")
    args = p.parse_args(argv)
    n = keep(args.src, args.dst)
    print(f"{args.dst}: {n} route runs of {args.src}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
