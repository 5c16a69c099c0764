"""Kill campaign: N random kills (SIGKILL, or SIGTERM with --signals) of the main process or of a
worker during a real `run`, `collect` or `train`, each followed by `--resume` (train: the same
command again), against one clean run of the same work.

    python tools/kill_campaign.py --kills 100 --routes smoke --policy idm --out results/kill_campaign
    python tools/kill_campaign.py --command collect --routes R.yaml --signals SIGKILL SIGTERM --kills 50
    python tools/kill_campaign.py --command train --data D --signals SIGKILL SIGTERM --kills 50

For every kill it checks the resumed folder: units lost (route runs, route files, the weights),
duplicated, misattributed (a score, status or file other than the clean run's: a crash charged to
the wrong route, a retry that did not happen), half-written (a checkpoint that claims to be one but
does not load; a route file the manifest does not list) and processes left behind (any descendant
of the killed command still alive 10 s later). Writes report.json and report.md into --out. Linux
(reads /proc)."""

from __future__ import annotations

import argparse
import contextlib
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
            with contextlib.suppress(OSError, IndexError, ValueError):
                parent_of[int(d.name)] = int((d / "stat").read_text().rsplit(")", 1)[1].split()[1])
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


def parent(pid: int) -> int:
    try:
        return int(Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[1])
    except (OSError, IndexError, ValueError):
        return 0


def is_worker(pid: int) -> bool:
    """A pool worker: a spawned process whose parent is not one (a policy's own process is a
    spawned child of its worker)."""
    return "spawn_main" in cmdline(pid) and "spawn_main" not in cmdline(parent(pid))


def command(args, out: Path, *extra) -> list[str]:
    base = [sys.executable, "-m", "caad_sim", args.command, "--out", str(out), "--quiet"]
    if args.command == "run":
        return [*base, "--routes", args.routes, "--policy", args.policy, "--jobs", str(args.jobs), "--seed",
                str(args.seed), *extra]
    if args.command == "collect":
        return [*base, "--routes", args.routes, "--jobs", str(args.jobs), "--seed", str(args.seed), *extra]
    # train has no --resume: a killed trainer leaves no checkpoint, and the same command starts again
    return [*base, "--data", args.data, "--config", args.config, "--epochs", str(args.epochs)]


def scored(out: Path) -> dict[str, tuple]:
    """What a finished folder holds, by its unit of work: route runs (run), route files (collect),
    the weights (train)."""
    if args_command == "collect":
        m = json.loads((out / "manifest.json").read_text())
        return {rid: (info["rows"], info["sha256"]) for rid, info in m["routes"].items()}
    if args_command == "train":
        import hashlib

        from caad_sim.model.checkpoint import load

        load(out)  # whole and loadable, or this raises
        return {"weights": hashlib.sha256((out / "model.safetensors").read_bytes()).hexdigest()}
    doc = json.loads((out / "checkpoint.json").read_text())
    return {r["route_id"]: (r["status"], json.dumps(r["scores"], sort_keys=True), r["num_infractions"])
            for r in doc["_checkpoint"]["records"]}


def finished(out: Path) -> bool:
    return (out / {"run": "checkpoint.json", "collect": "manifest.json", "train": "config.json"}[args_command]).exists()


def loadable_after_kill(out: Path) -> bool | None:
    """train: whether a checkpoint stands in the folder right after the kill (it must then be whole);
    None for the other commands, whose folders are checked after --resume."""
    if args_command != "train" or not (out / "config.json").exists():
        return None
    try:
        scored(out)
        return True
    except Exception:  # noqa: BLE001 (a half-written checkpoint that claims to be one: the failure we look for)
        return False


def unlisted(out: Path) -> int:
    """collect: route files in the folder that its manifest does not list (written but not recorded)."""
    if args_command != "collect" or not (out / "manifest.json").exists():
        return 0
    listed = {info["file"] for info in json.loads((out / "manifest.json").read_text())["routes"].values()}
    return sum(1 for p in out.glob("*.parquet") if p.name not in listed)


args_command = "run"


def trial(args, i: int, rng: random.Random, reference: dict, wall: float) -> dict:
    out = Path(args.out) / f"trial_{i:03d}"
    shutil.rmtree(out, ignore_errors=True)
    proc = subprocess.Popen(command(args, out), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                            start_new_session=True)
    delay = rng.uniform(0.3, 0.9 * wall)
    target = rng.choice(["main", "worker"]) if args.command != "train" else "main"
    how = rng.choice(args.signals)
    time.sleep(delay)
    tree = descendants(proc.pid)
    workers = [p for p in tree if is_worker(p)]
    victim = proc.pid if target == "main" or not workers else rng.choice(workers)
    killed = "main" if victim == proc.pid else "worker"
    landed = proc.poll() is None  # the run had not finished yet
    if landed:
        os.kill(victim, signal.SIGKILL if how == "SIGKILL" or killed == "worker" else signal.SIGTERM)
    proc.wait(timeout=600)
    end = time.monotonic() + 10
    while time.monotonic() < end and any(alive(p) for p in tree if p != victim):
        time.sleep(0.2)
    left = [p for p in tree if p != victim and alive(p)]
    for p in left:  # don't let one leak spoil the next trial
        os.kill(p, signal.SIGKILL)
    half = loadable_after_kill(out) is False
    litter = unlisted(out)
    if args.command == "train" and finished(out):
        resumed = subprocess.CompletedProcess([], 0)  # it had published its checkpoint before the kill
    else:
        resumed = subprocess.run(command(args, out, "--resume"), capture_output=True, text=True, timeout=900)
    try:
        got = scored(out) if finished(out) else {}
    except Exception:  # noqa: BLE001
        got, half = {}, True
    ids = Counter(list(got))
    if args.command == "run" and got:
        doc = json.loads((out / "checkpoint.json").read_text())
        ids = Counter(r["route_id"] for r in doc["_checkpoint"]["records"])
    folders = Counter("_".join(d.name.split("_")[:3]) for d in out.iterdir() if d.is_dir()) \
        if out.exists() and args.command == "run" else Counter()
    result = {
        "trial": i, "killed": killed, "signal": how if killed == "main" else "SIGKILL", "after_s": round(delay, 2),
        "landed": landed, "run_exit": proc.returncode, "resume_exit": resumed.returncode,
        "lost": sorted(set(reference) - set(got)),
        "duplicated": sorted({r for r, n in ids.items() if n > 1} | {r for r, n in folders.items() if n > 1}),
        "misattributed": sorted(r for r in got if r in reference and got[r] != reference[r]),
        "half_written": int(half) + litter,
        "left_behind": len(left),
    }
    if not args.keep:
        shutil.rmtree(out, ignore_errors=True)
    return result


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--command", choices=["run", "collect", "train"], default="run", help="the command to kill")
    p.add_argument("--kills", type=int, default=100)
    p.add_argument("--routes", default="smoke", help="run, collect: the route set")
    p.add_argument("--data", help="train: a data folder from `caad-sim collect`")
    p.add_argument("--config", default="tiny", help="train: the model configuration (default: tiny)")
    p.add_argument("--epochs", type=int, default=3, help="train: epochs (default: 3)")
    p.add_argument("--signals", nargs="+", choices=["SIGKILL", "SIGTERM"], default=["SIGKILL"],
                   help="what the main process is sent, drawn at random per trial (a worker always gets SIGKILL)")
    p.add_argument("--policy", default="idm")
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--rng", type=int, default=0, help="seed of the kill times and targets")
    p.add_argument("--out", default="results/kill_campaign")
    p.add_argument("--keep", action="store_true", help="keep each trial's results folder")
    args = p.parse_args()
    global args_command
    args_command = args.command
    if args.command == "train" and not args.data:
        p.error("--command train needs --data")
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
        bad = sum(bool(r["lost"] or r["duplicated"] or r["misattributed"] or r["half_written"] or r["left_behind"])
                  for r in rows)
        bar.set_postfix_str(f"bad trials {bad}")
    totals = {k: sum(len(r[k]) if isinstance(r[k], list) else r[k] for r in rows)
              for k in ("lost", "duplicated", "misattributed", "half_written", "left_behind")}
    by_target = Counter(r["killed"] for r in rows if r["landed"])
    report = {"settings": vars(args), "clean_run_s": round(wall, 2), "routes": len(reference), "kills": len(rows),
              "killed": dict(by_target), "signals": dict(Counter(r["signal"] for r in rows if r["landed"])),
              "totals": totals,
              "resume_exit_codes": dict(Counter(r["resume_exit"] for r in rows)), "trials": rows}
    (root / "report.json").write_text(json.dumps(report, indent=2) + "\n")
    what = {"run": f"{args.routes} with `{args.policy}`", "collect": args.routes, "train": f"{args.config} on {args.data}"}
    sigs = Counter(r["signal"] for r in rows if r["landed"] and r["killed"] == "main")
    md = [f"# Kill campaign: `caad-sim {args.command}`, {what[args.command]}, --jobs {args.jobs}", "",
          f"{len(rows)} trials: {by_target['main']} kills of the main process ({dict(sigs)}) and {by_target['worker']} "
          f"SIGKILLs of a worker ({len(rows) - sum(by_target.values())} came after the command had ended) at random "
          f"times within a {wall:.1f} s clean run of {len(reference)} units, each followed by "
          + ("the same command again." if args.command == "train" else "`--resume`."), "",
          "| units lost | duplicated | misattributed | half-written | processes left behind |", "|---:|---:|---:|---:|---:|",
          f"| {totals['lost']} | {totals['duplicated']} | {totals['misattributed']} | {totals['half_written']} "
          f"| {totals['left_behind']} |", ""]
    (root / "report.md").write_text("\n".join(md))
    print("\n".join(md))
    return 0 if not any(totals.values()) else 1


if __name__ == "__main__":
    sys.exit(main())
