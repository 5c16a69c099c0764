"""Two results folders side by side, route by route: the cross-engine report (the same policy on
SUMO and on highway-env) or a before/after of two checkpoints on one engine."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from caad_sim.atomic import write_json_atomic, write_text_atomic
from caad_sim.core.errors import SpecError
from caad_sim.metrics.record import RouteRecord, is_success, rep_of, route_id_of
from caad_sim.runner.readback import CHECKPOINT, read_results


def _load(folder: str | Path) -> tuple[dict, dict[str, RouteRecord]]:
    folder = Path(folder)
    run, records, _, _ = read_results(folder, lambda r: folder / r["save_name"] / "route_info.json")
    if not records:
        raise SpecError(folder / CHECKPOINT, "_checkpoint.records", "at least one scored route")
    return run, {_key(r): r for r in records}


def _key(record: RouteRecord) -> str:
    """A record's route id, with its repetition when it is not the first (`2084 rep1`)."""
    rep = rep_of(record)
    return route_id_of(record["route_id"]) + (f" rep{rep}" if rep else "")


def _label(run: dict, folder) -> str:
    """A column's name: the folder (two runs of one policy are told apart), then what ran in it."""
    name = Path(folder).name or str(folder)
    return f"{name} ({run.get('policy', '?')} on {run.get('backend', '?')})" if run else name


def _type(record: RouteRecord) -> str:
    return record["scenario_name"].rsplit("_", 1)[0]


def compare(a: str | Path, b: str | Path, wanted=None) -> dict:
    """Each route both folders scored, side by side; `wanted` (scenario.abilities.type_filter)
    keeps only the routes of some scenario types."""
    run_a, rec_a = _load(a)
    run_b, rec_b = _load(b)
    if wanted is not None:
        rec_a, rec_b = ({k: r for k, r in recs.items() if wanted(_type(r))} for recs in (rec_a, rec_b))
    common = [rid for rid in rec_a if rid in rec_b]
    if not common:
        raise SpecError(b, "routes" if wanted is None else "--types/--abilities",
                        f"at least one route also in {a}{' of the selected types' if wanted else ''} "
                        f"(A has {', '.join(sorted(rec_a)[:5])}; B has {', '.join(sorted(rec_b)[:5])})")
    rows: list[dict[str, Any]] = []
    for rid in sorted(common, key=lambda r: rec_a[r]["index"]):
        ra, rb = rec_a[rid], rec_b[rid]
        rows.append({
            "route_id": rid, "scenario_type": _type(ra),
            "ds_a": ra["scores"]["score_composed"], "ds_b": rb["scores"]["score_composed"],
            "status_a": ra["status"], "status_b": rb["status"],
            "success_a": is_success(ra), "success_b": is_success(rb),
            "delta": round(rb["scores"]["score_composed"] - ra["scores"]["score_composed"], 3),
        })
    mean = lambda xs: round(sum(xs) / len(xs), 3) if xs else None  # noqa: E731
    left = sorted(set(rec_a) ^ set(rec_b))
    return {
        "a": {"folder": str(a), "label": _label(run_a, a), "left_out": run_a.get("left_out", {})},
        "b": {"folder": str(b), "label": _label(run_b, b), "left_out": run_b.get("left_out", {})},
        "routes": rows, "only_in_one": left,
        "ds_a": mean([r["ds_a"] for r in rows]), "ds_b": mean([r["ds_b"] for r in rows]),
        "sr_a": mean([100.0 * r["success_a"] for r in rows]),  # Bench2Drive's success, as in the summary
        "sr_b": mean([100.0 * r["success_b"] for r in rows]),
        "max_abs_delta": max((abs(r["delta"]) for r in rows), default=0.0),
    }


def compare_markdown(c: dict) -> str:
    a, b = c["a"]["label"], c["b"]["label"]
    lines = [f"# {a} vs {b}", "",
             f"{len(c['routes'])} routes in both folders (`{c['a']['folder']}`, `{c['b']['folder']}`).", "",
             f"| | {a} | {b} |", "|---|---:|---:|",
             f"| Driving Score (these routes) | {c['ds_a']:.2f} | {c['ds_b']:.2f} |",
             f"| Success Rate (%) | {c['sr_a']:.2f} | {c['sr_b']:.2f} |", "",
             f"| route | type | DS {a} | DS {b} | Δ | status {a} | status {b} |", "|---|---|---:|---:|---:|---|---|"]
    for r in c["routes"]:
        lines.append(f"| {r['route_id']} | {r['scenario_type']} | {r['ds_a']:.2f} | {r['ds_b']:.2f} | {r['delta']:+.2f} "
                     f"| {r['status_a']} | {r['status_b']} |")
    for side in ("a", "b"):
        if c[side]["left_out"]:
            lines += ["", f"{c[side]['label']} left out {len(c[side]['left_out'])} routes: "
                      + ", ".join(sorted(c[side]["left_out"]))]
    return "\n".join(lines) + "\n"


def check_report_path(out: str | Path) -> Path:
    """Refuse a report path that names a folder, before anything is compared."""
    out = Path(out)
    if out.is_dir() or str(out).endswith(("/", "\\")) or not out.name:
        raise SpecError(out, "--out", "a report file path (.md, or .json for the numbers), not a folder")
    return out


def write_report(c: dict, out: str | Path) -> None:
    out = check_report_path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    if out.suffix == ".json":
        write_json_atomic(out, c)
    else:
        write_text_atomic(out, compare_markdown(c))
