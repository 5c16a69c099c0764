"""The results folder: a leaderboard-format checkpoint.json (rewritten atomically after every
route), a Bench2Drive metric_info.json per route, route_info.json (our own per-route facts and
event log), summary.json and summary.md."""

from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path

from caad_sim.metrics.summary import LABELS, global_record, leaderboard_values
from caad_sim.scenario.errors import SpecError

CHECKPOINT = "checkpoint.json"
RUN = "run.json"
# Run settings that must match for --resume to continue a folder.
RUN_KEYS = ("route_set", "route_ids", "policy", "seed", "backend")


def write_json_atomic(path: Path, obj) -> None:
    path = Path(path)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w") as f:
            json.dump(obj, f, indent=2)
            f.write("\n")
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def _read_json(path: Path, what: str):
    try:
        return json.loads(Path(path).read_text())
    except json.JSONDecodeError as e:
        raise SpecError(path, "<file>", f"a valid {what} JSON file (line {e.lineno}: {e.msg})") from None


class ResultsFolder:
    def __init__(self, out: str | Path):
        self.out = Path(out)

    def open(self, run: dict, resume: bool) -> tuple[dict, list[dict]]:
        """Prepare the folder for `run`; returns the run settings in force and the records already
        written (on --resume)."""
        try:
            self.out.mkdir(parents=True, exist_ok=True)
            probe = self.out / ".write-test"
            probe.write_text("")
            probe.unlink()
        except OSError as e:
            raise SpecError(self.out, "--out", f"a writable folder ({e.strerror})") from None
        ckpt = self.out / CHECKPOINT
        if ckpt.exists() and not resume:
            raise SpecError(self.out, "--out", "an empty results folder, or --resume to continue this one "
                            "(it already holds a checkpoint.json)")
        if not resume or not ckpt.exists():
            write_json_atomic(self.out / RUN, run)
            return run, []
        old = _read_json(self.out / RUN, "run") if (self.out / RUN).exists() else {}
        for k in RUN_KEYS:
            if old.get(k) != run.get(k):
                raise SpecError(self.out / RUN, k, f"the same value as this run to --resume ({run.get(k)!r})", old.get(k))
        records = _read_json(ckpt, "checkpoint")["_checkpoint"]["records"]
        return {**run, "started": old.get("started", run["started"])}, records

    def write_route(self, save_name: str, metric_info: dict, route_info: dict) -> None:
        folder = self.out / save_name
        folder.mkdir(parents=True, exist_ok=True)
        write_json_atomic(folder / "metric_info.json", metric_info)
        write_json_atomic(folder / "route_info.json", route_info)

    def write_checkpoint(self, records: list[dict], total: int, finished: bool) -> dict:
        records = sorted(records, key=lambda r: r["index"])
        glob = global_record(records, total)
        doc = {
            "_checkpoint": {"global_record": glob, "progress": [len(records), total], "records": records},
            "entry_status": "Finished" if finished else "Started",
            "eligible": finished,
            "sensors": [],
            "values": leaderboard_values(glob),
            "labels": LABELS,
        }
        write_json_atomic(self.out / CHECKPOINT, doc)
        return doc

    def load_route_files(self, records: list[dict]) -> tuple[dict, dict]:
        infos, metrics = {}, {}
        for r in records:
            folder = self.out / r["save_name"]
            infos[r["route_id"]] = _read_json(folder / "route_info.json", "route_info")
            metrics[r["route_id"]] = _read_json(folder / "metric_info.json", "metric_info")
        return infos, metrics

    def write_summary(self, summary: dict, markdown: str) -> None:
        write_json_atomic(self.out / "summary.json", summary)
        (self.out / "summary.md").write_text(markdown)


def summary_markdown(summary: dict, run: dict) -> str:
    fmt = lambda v: "n/a" if v is None else f"{v:.2f}"  # noqa: E731
    lines = [
        f"# caad-sim results: {run['route_set']} with `{run['policy']}` (seed {run['seed']}, {run['backend']})", "",
        f"{summary['routes_evaluated']} of {summary['routes_total']} routes evaluated.", "",
        "| Driving Score | Success Rate (%) | Efficiency | Comfortness (B2D) | Comfortness (corrected) |",
        "|---:|---:|---:|---:|---:|",
        f"| {fmt(summary['driving_score'])} | {fmt(summary['success_rate'])} | {fmt(summary['efficiency'])} "
        f"| {fmt(summary['comfortness'])} | {fmt(summary['comfortness_corrected'])} |", "",
        "| " + " | ".join(summary["abilities"]) + " |", "|" + "---:|" * len(summary["abilities"]),
        "| " + " | ".join(fmt(v) for v in summary["abilities"].values()) + " |", "",
        "## Per scenario type", "", "| type | routes | DS | SR (%) |", "|---|---:|---:|---:|",
    ]
    for t, v in summary["per_type"].items():
        lines.append(f"| {t} | {v['routes']} | {fmt(v['driving_score'])} | {fmt(v['success_rate'])} |")
    lines += ["", "## Per route", "", "| route | type | status | RC | penalty | DS |", "|---|---|---|---:|---:|---:|"]
    for r in summary["per_route"]:
        lines.append(f"| {r['route_id']} | {r['scenario_type']} | {r['status']} | {fmt(r['score_route'])} "
                     f"| {r['score_penalty']:.3f} | {fmt(r['score_composed'])} |")
    return "\n".join(lines) + "\n"
