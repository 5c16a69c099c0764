"""The run's scores as Rerun recordings: `summary.rrd` of one run (`caad-sim run --rerun`) and the
side-by-side of two runs (`caad-sim compare BASE NEW --rerun FILE.rrd`).

Entity layout (docs/replay.md): bar charts under /scores (their view names say which bar is which),
the report as markdown under /report, and one row per route run on the `route_run` timeline under
/routes (a table in the dataframe view), each naming the file of that route's recording."""

from __future__ import annotations

import os
from pathlib import Path

from caad_sim.atomic import unlink_link
from caad_sim.scenario.abilities import ABILITIES

HEADLINE = (("driving_score", "DS"), ("success_rate", "SR"), ("comfortness", "Comfort (B2D)"),
            ("comfortness_corrected", "Comfort (corrected)"))
RED, GREEN, BLUE, GREY = (220, 60, 50), (60, 170, 90), (70, 130, 220), (150, 150, 150)


def _stream(path: Path, recording_id: str):
    import rerun as rr

    rec = rr.RecordingStream("caad-sim", recording_id=recording_id, send_properties=False)
    rec.set_log_time_enabled(False)  # wall-clock timestamps would break byte-equal reruns
    path.parent.mkdir(parents=True, exist_ok=True)
    return rr, rec


def _write(rec, path: Path, blueprint) -> Path:
    """Write the file under a temporary name and rename it: a reader never sees half a recording."""
    part = path.with_name(path.name + ".part")
    unlink_link(part)  # Rerun opens the name itself: a link planted there must not be followed
    rec.save(str(part), default_blueprint=blueprint)
    return part


def _finish(rec, part: Path, path: Path) -> None:
    rec.disconnect()  # writes the footer
    os.replace(part, path)


def _values(d: dict, keys) -> list[float]:
    return [float(d.get(k) or 0.0) for k in keys]


def log_run_summary(summary: dict, run: dict, folder: str | Path, recordings: dict[str, str]) -> Path:
    """summary.rrd in `folder`: DS, SR, Comfortness and the five abilities as bar charts, Efficiency
    (which runs past 100) as its own, the per-route DS as a bar chart and a table whose rows name
    each route's recording (`recordings`: record name -> file name)."""
    import rerun.blueprint as rrb

    from caad_sim.runner.results import summary_markdown
    from caad_sim.viz.replay import SUMMARY_RRD

    path = Path(folder) / SUMMARY_RRD
    rr, rec = _stream(path, "run_summary")
    routes = summary["per_route"]
    bp = rrb.Blueprint(rrb.Horizontal(
        rrb.Vertical(rrb.BarChartView(origin="/scores/headline", name=" · ".join(n for _, n in HEADLINE)),
                     rrb.BarChartView(origin="/scores/abilities", name=" · ".join(ABILITIES)),
                     rrb.BarChartView(origin="/scores/efficiency", name="Efficiency"),
                     rrb.BarChartView(origin="/scores/per_route", name="DS per route run (table order)")),
        rrb.Vertical(rrb.TextDocumentView(origin="/report", name="summary"),
                     rrb.DataframeView(origin="/routes", name="routes")),
        column_shares=[2, 3]), collapse_panels=True)
    part = _write(rec, path, bp)
    rec.log("/scores/headline", rr.BarChart(_values(summary, [k for k, _ in HEADLINE]), color=BLUE), static=True)
    rec.log("/scores/abilities", rr.BarChart(_values(summary["abilities"], ABILITIES), color=BLUE), static=True)
    rec.log("/scores/efficiency", rr.BarChart([float(summary["efficiency"] or 0.0)], color=GREY), static=True)
    rec.log("/scores/per_route", rr.BarChart([float(r["score_composed"]) for r in routes], color=BLUE), static=True)
    rec.log("/report", rr.TextDocument(summary_markdown(summary, run), media_type=rr.MediaType.MARKDOWN), static=True)
    for i, r in enumerate(routes):
        rec.set_time("route_run", sequence=i)
        rec.log("/routes", rr.AnyValues(route=r["route_id"], scenario_type=r["scenario_type"], status=r["status"],
                                        driving_score=float(r["score_composed"]), success=bool(r["success"]),
                                        recording=recordings.get(r["route_id"], "")))
    _finish(rec, part, path)
    return path


def log_comparison(g: dict, out: str | Path) -> Path:
    """Two runs side by side from the gate's report: BASE and NEW per ability, ΔDS per route with
    the routes that got worse in red, and the gate's markdown."""
    import rerun.blueprint as rrb

    from caad_sim.runner.gate import gate_markdown

    path = Path(out)
    rr, rec = _stream(path, "comparison")
    bp = rrb.Blueprint(rrb.Horizontal(
        rrb.Vertical(rrb.BarChartView(origin="/scores/abilities", name="ability success (%): BASE blue, NEW green, "
                                      + " · ".join(ABILITIES)),
                     rrb.BarChartView(origin="/scores/delta", name="ΔDS per route (NEW − BASE); red: got worse")),
        rrb.Vertical(rrb.TextDocumentView(origin="/report", name="gate"),
                     rrb.DataframeView(origin="/routes", name="routes")),
        column_shares=[2, 3]), collapse_panels=True)
    part = _write(rec, path, bp)
    abilities = g["abilities"]
    rec.log("/scores/abilities/base", rr.BarChart([abilities[a]["success_base"] if a in abilities else 0.0
                                                   for a in ABILITIES], color=BLUE), static=True)
    rec.log("/scores/abilities/new", rr.BarChart([abilities[a]["success_new"] if a in abilities else 0.0
                                                  for a in ABILITIES], color=GREEN), static=True)
    deltas = [r["ds_new"] - r["ds_base"] for r in g["per_route"]]
    worse = [bool(r["worse_runs"]) for r in g["per_route"]]
    rec.log("/scores/delta/all", rr.BarChart([0.0 if w else d for d, w in zip(deltas, worse)], color=GREY), static=True)
    rec.log("/scores/delta/worse", rr.BarChart([d if w else 0.0 for d, w in zip(deltas, worse)], color=RED), static=True)
    rec.log("/report", rr.TextDocument(gate_markdown(g), media_type=rr.MediaType.MARKDOWN), static=True)
    recordings = {w["route_id"]: w["recording_new"] or "" for w in g["worse"]}
    for i, r in enumerate(g["per_route"]):
        rec.set_time("route_run", sequence=i)
        rec.log("/routes", rr.AnyValues(route=r["route_id"], ds_base=float(r["ds_base"]), ds_new=float(r["ds_new"]),
                                        delta=float(r["ds_new"] - r["ds_base"]), got_worse=bool(r["worse_runs"]),
                                        recording_new=recordings.get(r["route_id"], "")))
    _finish(rec, part, path)
    return path
