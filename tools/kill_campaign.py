"""Kill campaign: N random SIGKILLs of the main process or of a worker during a real run, each
followed by `--resume`, against one clean run of the same routes.

    python tools/kill_campaign.py --kills 100 --routes smoke --policy idm --out results/kill_campaign

For every kill it checks the resumed folder: routes lost (not recorded), duplicated (recorded or
written twice), misattributed (a score or status other than the clean run's: a crash charged to the
wrong route, or a retry that did not happen) and processes left behind (any descendant of the killed
run still alive 10 s later). Writes report.json and report.md into --out. Linux (reads /proc)."""

from __future__ import annotations

import argparse
import json
import os
import random
import shutil
import signal
import subprocess
import sys
import time
from collections import Counter
from pathlib import Path


def descendants(pid: int) -> list[int]:
    parent_of = {}
    for d in Path("/proc").iterdir():
        if d.name.isdigit():
            try:
                parent_of[int(d.name)] = int((d / "stat").read_text().rsplit(")", 1)[1].split()[1])
            except (OSError, IndexError, ValueError):
                pass
    out, frontier = [], [pid]
    while frontier:
        parent = frontier.pop()
        kids = [c for c, p in parent_of.items() if p == parent]
        out += kids
        frontier += kids
    return out


def alive(pid: int) -> bool:
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def cmdline(pid: int) -> str:
    try:
        return Path(f"/proc/{pid}/cmdline").read_bytes().replace(b"\0", b" ").decode(errors="replace")
    except OSError:
        return ""


def is_worker(pid: int) -> bool:
    return "spawn_main" in cmdline(pid)


def command(args, out: Path, *extra) -> list[str]:
    return [sys.executable, "-m", "caad_sim", "run", "--routes", args.routes, "--policy", args.policy,
            "--jobs", str(args.jobs), "--seed", str(args.seed), "--out", str(out), "--quiet", *extra]


def scored(out: Path) -> dict[str, tuple]:
    doc = json.loads((out / "checkpoint.json").read_text())
    return {r["route_id"]: (r["status"], json.dumps(r["scores"], sort_keys=True), r["num_infractions"])
            for r in doc["_checkpoint"]["records"]}


def trial(args, i: int, rng: random.Random, reference: dict, wall: float) -> dict:
    out = Path(args.out) / f"trial_{i:03d}"
    shutil.rmtree(out, ignore_errors=True)
    proc = subprocess.Popen(command(args, out), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                            start_new_session=True)
    delay = rng.uniform(0.3, 0.9 * wall)
    target = rng.choice(["main", "worker"])
    time.sleep(delay)
    tree = descendants(proc.pid)
    workers = [p for p in tree if is_worker(p)]
    victim = proc.pid if target == "main" or not workers else rng.choice(workers)
    killed = "main" if victim == proc.pid else "worker"
    landed = proc.poll() is None  # the run had not finished yet
    if landed:
        os.kill(victim, signal.SIGKILL)
    proc.wait(timeout=600)
    end = time.monotonic() + 10
    while time.monotonic() < end and any(alive(p) for p in tree if p != victim):
        time.sleep(0.2)
    left = [p for p in tree if p != victim and alive(p)]
    for p in left:  # don't let one leak spoil the next trial
        os.kill(p, signal.SIGKILL)
    resumed = subprocess.run(command(args, out, "--resume"), capture_output=True, text=True, timeout=900)
    got = scored(out) if (out / "checkpoint.json").exists() else {}
    doc = json.loads((out / "checkpoint.json").read_text()) if got else {"_checkpoint": {"records": []}}
    ids = Counter(r["route_id"] for r in doc["_checkpoint"]["records"])
    folders = Counter("_".join(d.name.split("_")[:3]) for d in out.iterdir() if d.is_dir()) if out.exists() else Counter()
    result = {
        "trial": i, "killed": killed, "after_s": round(delay, 2), "landed": landed, "run_exit": proc.returncode,
        "resume_exit": resumed.returncode,
        "lost": sorted(set(reference) - set(got)),
        "duplicated": sorted({r for r, n in ids.items() if n > 1} | {r for r, n in folders.items() if n > 1}),
        "misattributed": sorted(r for r in got if r in reference and got[r] != reference[r]),
        "left_behind": len(left),
    }
    if not args.keep:
        shutil.rmtree(out, ignore_errors=True)
    return result


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--kills", type=int, default=100)
    p.add_argument("--routes", default="smoke")
    p.add_argument("--policy", default="idm")
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--rng", type=int, default=0, help="seed of the kill times and targets")
    p.add_argument("--out", default="results/kill_campaign")
    p.add_argument("--keep", action="store_true", help="keep each trial's results folder")
    args = p.parse_args()
    if not sys.platform.startswith("linux"):
        print("kill_campaign: Linux only (reads /proc)", file=sys.stderr)
        return 2
    root = Path(args.out)
    shutil.rmtree(root, ignore_errors=True)
    root.mkdir(parents=True)
    t0 = time.monotonic()
    subprocess.run(command(args, root / "clean"), check=True, stdout=subprocess.DEVNULL)
    wall = time.monotonic() - t0
    reference = scored(root / "clean")
    rng = random.Random(args.rng)
    rows = []
    from tqdm import tqdm

    bar = tqdm(range(args.kills), unit="kill", desc="kill campaign")
    for i in bar:
        rows.append(trial(args, i, rng, reference, wall))
        bad = sum(bool(r["lost"] or r["duplicated"] or r["misattributed"] or r["left_behind"]) for r in rows)
        bar.set_postfix_str(f"bad trials {bad}")
    totals = {k: sum(len(r[k]) if isinstance(r[k], list) else r[k] for r in rows)
              for k in ("lost", "duplicated", "misattributed", "left_behind")}
    by_target = Counter(r["killed"] for r in rows if r["landed"])
    report = {"settings": vars(args), "clean_run_s": round(wall, 2), "routes": len(reference), "kills": len(rows),
              "killed": dict(by_target), "totals": totals,
              "resume_exit_codes": dict(Counter(r["resume_exit"] for r in rows)), "trials": rows}
    (root / "report.json").write_text(json.dumps(report, indent=2) + "\n")
    md = [f"# Kill campaign: {args.routes} with `{args.policy}`, --jobs {args.jobs}", "",
          f"{len(rows)} trials: {by_target['main']} SIGKILLs of the main process and {by_target['worker']} of a worker "
          f"({len(rows) - sum(by_target.values())} came after the run had ended) at random times within a {wall:.1f} s "
          f"clean run of {len(reference)} routes, each followed by `--resume`.", "",
          "| routes lost | duplicated | misattributed | processes left behind |", "|---:|---:|---:|---:|",
          f"| {totals['lost']} | {totals['duplicated']} | {totals['misattributed']} | {totals['left_behind']} |", ""]
    (root / "report.md").write_text("\n".join(md))
    print("\n".join(md))
    return 0 if not any(totals.values()) else 1


if __name__ == "__main__":
    sys.exit(main())
