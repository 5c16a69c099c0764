"""The results folder: a leaderboard-format checkpoint.json (rewritten atomically after every
route), a Bench2Drive metric_info.json per route, route_info.json (our own per-route facts and
event log), summary.json and summary.md."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

from caad_sim import STEP_S
from caad_sim.atomic import FolderLock, write_json_atomic, write_text_atomic
from caad_sim.core.errors import SpecError
from caad_sim.metrics.record import RouteRecord, record_name
from caad_sim.metrics.summary import HEADLINE_LABELS, LABELS, global_record, leaderboard_values
from caad_sim.runner.readback import (
    CHECKPOINT,
    RUN,
    checked_route_info,
    checkpoint_records,
    progress,
    read_json,
    read_run,
    verify_scores,
)

LOCK = ".lock"  # held (flock) by the one run writing the folder; the OS drops it when that run dies
# Run settings that must match for --resume to continue a folder.
# 2: route_info.json keeps the numbers of the events (min-speed percentages, metres outside the
# route lanes), which the summary and the global record are computed from.
RESULTS_FORMAT = 2
RUN_KEYS = ("route_set", "route_ids", "routes_sha256", "policy", "checkpoint", "seed", "backend", "roads",
            "controller", "controller_revision", "reps", "results_format")
# what a run.json written before the key existed meant
RUN_DEFAULTS = {"reps": 1, "results_format": 1, "controller": "hipad", "controller_revision": 1, "roads": "template"}


class ResultsFolder:
    def __init__(self, out: str | Path):
        if not str(out).strip():
            raise SpecError("--out", "--out", "a folder path", str(out))
        self.out = Path(out)
        self._lock: FolderLock | None = None

    def inside(self, *parts: str) -> Path:
        """A path under the folder; refuses one that would leave it (a hostile id or town) or that
        is a symlink (a planted link would send the write elsewhere, even inside the folder)."""
        path = self.out.joinpath(*parts)
        if not path.resolve().is_relative_to(self.out.resolve()):
            raise SpecError(self.out, "save_name", "a path inside the results folder", str(path))
        if path.is_symlink():
            raise SpecError(path, "<file>", "a plain file or folder of the results, not a symlink", os.readlink(path))
        return path

    def lock(self) -> None:
        """Take the folder for this run, or refuse: two writers would mix their results."""
        self._lock = FolderLock(self.out / LOCK, "results folder").acquire()

    def close(self) -> None:
        if self._lock is not None:
            self._lock.release()
            self._lock = None

    def open(self, run: dict, resume: bool) -> tuple[dict, list[RouteRecord]]:
        """Lock the folder and prepare it for `run`; returns the run settings in force and the
        records already written (on --resume)."""
        try:
            self.out.mkdir(parents=True, exist_ok=True)
            fd, probe = tempfile.mkstemp(dir=self.out, prefix=".write-test.")  # a fresh name: nothing to follow
            os.close(fd)
            os.unlink(probe)
        except OSError as e:
            raise SpecError(self.out, "--out", f"a writable folder ({e.strerror})") from None
        self.lock()
        try:
            return self._prepare(run, resume)
        except BaseException:
            self.close()
            raise

    def _prepare(self, run: dict, resume: bool) -> tuple[dict, list[RouteRecord]]:
        ckpt = self.out / CHECKPOINT
        if ckpt.exists() and not resume:
            raise SpecError(self.out, "--out", "an empty results folder, or --resume to continue this one "
                            "(it already holds a checkpoint.json)")
        if not resume or not ckpt.exists():
            write_json_atomic(self.out / RUN, run)
            return run, []
        old = read_run(self.out)
        for k in RUN_KEYS:
            if k == "routes_sha256" and old.get(k) != run.get(k):
                raise SpecError(self.out / RUN, k, "the route definitions this folder was run with to --resume (a "
                                "route entry or its scenario file changed since, or the folder predates the check)")
            if old.get(k, RUN_DEFAULTS.get(k)) != run.get(k, RUN_DEFAULTS.get(k)):
                raise SpecError(self.out / RUN, k, f"the same value as this run to --resume ({run.get(k)!r})", old.get(k))
        doc = read_json(ckpt, "checkpoint")
        records = checkpoint_records(doc, ckpt)
        progress(doc, ckpt, records)
        wanted = {record_name(rid, k) for rid in run["route_ids"] for k in range(run.get("reps", 1))}
        stray = [r["route_id"] for r in records if r["route_id"] not in wanted]
        if stray:
            raise SpecError(ckpt, "_checkpoint.records", "records of this run's routes only", stray[0])
        return {**run, "started": old.get("started", run["started"])}, records

    def write_route(self, save_name: str, metric_info: dict, route_info: dict) -> None:
        folder = self.inside(save_name)
        folder.mkdir(parents=True, exist_ok=True)
        write_json_atomic(self.inside(save_name, "metric_info.json"), metric_info)
        write_json_atomic(self.inside(save_name, "route_info.json"), route_info)

    def write_checkpoint(self, records: list[RouteRecord], total: int, finished: bool, route_info: dict[str, dict]) -> dict:
        records = sorted(records, key=lambda r: r["index"])
        glob = global_record(records, total, route_info)
        doc = {
            "_checkpoint": {"global_record": glob, "progress": [len(records), total], "records": records},
            "entry_status": "Finished" if finished else "Started",
            "eligible": finished,
            "sensors": [],
            "values": leaderboard_values(glob),
            "labels": LABELS,
        }
        write_json_atomic(self.out / CHECKPOINT, doc)  # a link there is replaced, not followed
        return doc

    def load_route_info(self, records: list[RouteRecord]) -> dict[str, dict]:
        """Each record's route_info.json, checked, with the record's scores re-derived from it."""
        infos = {}
        for r in records:
            path = self.inside(r["save_name"], "route_info.json")
            infos[r["route_id"]] = checked_route_info(read_json(path, "route_info"), path, r)
            verify_scores(r, infos[r["route_id"]], path)
        return infos

    def load_metric_info(self, records: list[RouteRecord]) -> dict[str, dict]:
        return {r["route_id"]: read_json(self.inside(r["save_name"]) / "metric_info.json", "metric_info") for r in records}

    def write_summary(self, summary: dict, markdown: str) -> None:
        write_json_atomic(self.out / "summary.json", summary)
        write_text_atomic(self.out / "summary.md", markdown)


def summary_markdown(summary: dict, run: dict) -> str:
    fmt = lambda v: "n/a" if v is None else f"{v:.2f}"  # noqa: E731
    lines = [
        f"# caad-sim results: {run['route_set']} with `{run['policy']}`"
        + (" (privileged: it reads the ground truth)" if run.get("privileged") else "")
        + f" (seed {run['seed']}, {run['backend']}"
        + (f", {run['reps']} repetitions)" if run.get("reps", 1) > 1 else ")"), "",
        f"{summary['routes_evaluated']} of {summary['routes_total']} routes evaluated.", "",
        "| Driving Score | Success Rate (%) | Efficiency | Comfortness (B2D) | Comfortness (corrected) |",
        "|---:|---:|---:|---:|---:|",
        f"| {fmt(summary['driving_score'])} | {fmt(summary['success_rate'])} | {fmt(summary['efficiency'])} "
        f"| {fmt(summary['comfortness'])} | {fmt(summary['comfortness_corrected'])} |", "",
        "| " + " | ".join(summary["abilities"]) + " |", "|" + "---:|" * len(summary["abilities"]),
        "| " + " | ".join(fmt(v) for v in summary["abilities"].values()) + " |", "",
        *reps_markdown(summary.get("repetitions"), run["seed"]),
        "## Per scenario type", "", "| type | routes | DS | SR (%) |", "|---|---:|---:|---:|",
    ]
    for t, v in summary["per_type"].items():
        lines.append(f"| {t} | {v['routes']} | {fmt(v['driving_score'])} | {fmt(v['success_rate'])} |")
    lines += ["", "## Per route", "", "| route | type | status | RC | penalty | DS |", "|---|---|---|---:|---:|---:|"]
    for r in summary["per_route"]:
        lines.append(f"| {r['route_id']} | {r['scenario_type']} | {r['status']} | {fmt(r['score_route'])} "
                     f"| {r['score_penalty']:.3f} | {fmt(r['score_composed'])} |")
    return "\n".join(lines + infractions_markdown(summary["per_route"])) + "\n"


def infractions_markdown(per_route: list[dict]) -> list[str]:
    """Each route run's infractions (criterion, time, the other actor) and its recording."""
    hit = [r for r in per_route if r.get("infractions") or r.get("min_speed_infractions") or r.get("recording")]
    if not hit:
        return []
    lines = ["", "## Infractions per route", "", "| route | t (s) | infraction | other actor | recording |",
             "|---|---:|---|---|---|"]
    for r in hit:
        rec = f"[{r['recording']}]({r['recording']})" if r.get("recording") else ""
        rows = [(f"{e['step'] * STEP_S:.1f}", e["key"], f"`{e['other']}`" if e["other"] else "") for e in r.get("infractions", [])]
        if r.get("min_speed_infractions"):
            rows.append(("", f"min_speed_infractions: slower than the traffic at {r['min_speed_infractions']} "
                             "of the checks", ""))
        for k, (t, key, other) in enumerate(rows or [("", "none", "")]):
            lines.append(f"| {r['route_id'] if k == 0 else ''} | {t} | {key} | {other} | {rec if k == 0 else ''} |")
    return lines


def reps_markdown(reps: dict | None, seed: int) -> list[str]:
    """The spread over repetitions (traffic seeds seed ... seed + reps - 1): one row per headline number."""
    if not reps:
        return []
    names = {**HEADLINE_LABELS, "ability_mean": "Ability mean"}
    lines = [f"## Over {reps['reps']} repetitions (traffic seeds {seed} to {seed + reps['reps'] - 1})", "",
             "| | mean | std | min | max |", "|---|---:|---:|---:|---:|"]
    for key, name in names.items():
        s = reps["spread"].get(key)
        if s:
            lines.append(f"| {name} | {s['mean']:.2f} | {s['std']:.2f} | {s['min']:.2f} | {s['max']:.2f} |")
    return lines + [""]
