"""`caad-sim report RESULTS... --out report.html`: one self-contained HTML page for a run or a
comparison of runs: the headline numbers, DS/SR and the five abilities as bar charts, per-type and
per-route tables with each route run's infractions, the gate verdict of two runs, links to the
recordings and a top-down thumbnail of each failed route at its first infraction.

Every number is re-derived from the folder's records (so a --types/--abilities selection is scored
as a run of its own); without a selection they are summary.json's. Everything a folder holds is
escaped: a route id or message cannot add markup or script to the page."""

from __future__ import annotations

import base64
import html
import io
import os
from dataclasses import dataclass
from pathlib import Path

from caad_sim import STEP_S, __version__
from caad_sim.core.errors import SpecError
from caad_sim.metrics.record import RouteRecord, route_id_of
from caad_sim.metrics.summary import HEADLINE_LABELS, summarize
from caad_sim.runner.readback import read_json, read_results

PALETTE = ("#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b")
THUMB = (360, 360)


@dataclass
class RunView:
    folder: Path
    label: str
    run: dict
    summary: dict
    records: dict[str, RouteRecord]  # by record name (RouteScenario_<id>_rep<k>)
    per_route: dict[str, dict]  # summary rows by record name


def load_run(folder: str | Path, wanted=None) -> RunView:
    """A results folder's records, re-scored (only the routes of the types `wanted` keeps)."""
    folder = Path(folder)
    run, records, infos, _ = read_results(folder, lambda r: folder / r["save_name"] / "route_info.json")
    if wanted is not None:
        records = [r for r in records if wanted(infos[r["route_id"]]["scenario_type"])]
    if not records:
        raise SpecError(folder, "--types/--abilities" if wanted else "checkpoint.json",
                        "at least one scored route" + (" of the selected types" if wanted else ""))
    # a trimmed folder (the gate's baselines keep only the records) has no per-step frames: its
    # Comfortness is summary.json's where the page shows the whole run, else not known
    paths = {r["route_id"]: folder / r["save_name"] / "metric_info.json" for r in records}
    metrics = {k: read_json(p, "metric_info") for k, p in paths.items() if p.is_file()}
    saved = read_json(folder / "summary.json", "summary") if (folder / "summary.json").is_file() else None
    total = int(saved.get("routes_total", len(records))) if wanted is None and saved else len(records)
    summary = summarize(records, infos, metrics, total)
    if len(metrics) < len(records):
        for key in ("comfortness", "comfortness_corrected"):
            summary[key] = saved.get(key) if wanted is None and saved else None
    label = f"{folder.name or folder} ({run.get('policy', '?')} on {run.get('backend', '?')})"
    return RunView(folder, label, run, summary, {r["route_id"]: r for r in records},
                   {r["route_id"]: r for r in summary["per_route"]})


# --- pieces of the page --------------------------------------------------------------------------

def _e(x) -> str:
    return html.escape(str(x), quote=True)


def _fmt(v, digits: int = 2) -> str:
    return "n/a" if v is None else f"{v:.{digits}f}"


def bar_chart(title: str, categories: list[str], series: list[tuple[str, list[float | None]]], ymax: float = 100.0,
              chart_id: str = "") -> str:
    """A grouped bar chart as inline SVG: one group per category, one bar per series."""
    width, left, bottom, top = max(360, 70 * len(categories) * max(1, len(series)) ** 0.5 + 80), 44, 44 + 15 * len(series), 28
    height = 200 + bottom + top
    plot_w, plot_h = width - left - 12, height - bottom - top
    group = plot_w / max(len(categories), 1)
    bar = group * 0.8 / max(len(series), 1)
    parts = [f'<svg class="chart" id="{_e(chart_id)}" viewBox="0 0 {width:.0f} {height}" width="{width:.0f}" '
             f'height="{height}" role="img" aria-label="{_e(title)}">',
             f'<text x="{left}" y="16" class="ct">{_e(title)}</text>']
    for k in range(6):
        tick = ymax * k / 5
        y = top + plot_h - plot_h * k / 5
        parts.append(f'<line x1="{left}" x2="{left + plot_w}" y1="{y:.1f}" y2="{y:.1f}" class="grid"/>'
                     f'<text x="{left - 6}" y="{y + 4:.1f}" class="ax" text-anchor="end">{tick:g}</text>')
    for i, cat in enumerate(categories):
        for j, (name, values) in enumerate(series):
            v = values[i]
            x = left + i * group + group * 0.1 + j * bar
            h = 0.0 if v is None else plot_h * max(0.0, min(v, ymax)) / ymax
            parts.append(f'<rect x="{x:.1f}" y="{top + plot_h - h:.1f}" width="{bar * 0.92:.1f}" height="{h:.1f}" '
                         f'fill="{PALETTE[j % len(PALETTE)]}"><title>{_e(name)}: {_e(_fmt(v))}</title></rect>')
            if len(series) * len(categories) <= 24:
                parts.append(f'<text x="{x + bar * 0.46:.1f}" y="{top + plot_h - h - 3:.1f}" class="val" '
                             f'text-anchor="middle">{_e(_fmt(v, 1))}</text>')
        parts.append(f'<text x="{left + (i + 0.5) * group:.1f}" y="{top + plot_h + 16}" class="ax" '
                     f'text-anchor="middle">{_e(cat.replace("_", " "))}</text>')
    for j, (name, _) in enumerate(series):  # the legend, one series a line under the axis
        y, x = top + plot_h + 36 + 15 * j, left
        parts.append(f'<rect x="{x:.1f}" y="{y - 9}" width="10" height="10" fill="{PALETTE[j % len(PALETTE)]}"/>'
                     f'<text x="{x + 14:.1f}" y="{y}" class="ax">{_e(name[:80])}</text>')
    parts.append("</svg>")
    return "".join(parts)


def _table(table_id: str, header: list[str], rows: list[list[str]], numeric: frozenset[int] | set[int] = frozenset()) -> str:
    """Cells are already escaped HTML; a header click sorts the table (the page's script)."""
    head = "".join(f'<th class="{"num" if i in numeric else ""}">{h}</th>' for i, h in enumerate(header))
    body = "".join("<tr>" + "".join(f'<td class="{"num" if i in numeric else ""}">{c}</td>' for i, c in enumerate(r))
                   + "</tr>" for r in rows)
    return f'<table class="sortable" id="{_e(table_id)}"><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>'


def _infractions_html(row: dict | None) -> str:
    if row is None:
        return ""
    items = [f'{_e(i["key"])} <span class="t">t={i["step"] * STEP_S:.1f} s</span>'
             + (f' <code>{_e(i["other"])}</code>' if i["other"] else "") for i in row.get("infractions", [])]
    if row.get("min_speed_infractions"):
        items.append(f'<span class="t">slower than traffic at {int(row["min_speed_infractions"])} checks</span>')
    return "<br>".join(items)


def _thumbnail(rrd: Path, row: dict) -> str | None:
    """A top-down PNG (base64) of the route run at its first infraction, else its last step."""
    from PIL import Image

    from caad_sim.viz.frames import FrameRenderer, read_recording

    try:
        layer, frames = read_recording(rrd)
    except SpecError:
        return None
    step = row["infractions"][0]["step"] if row.get("infractions") else frames[-1].step
    frame = min(frames, key=lambda f: abs(f.step - step))
    first = row["infractions"][0] if row.get("infractions") else None
    note = f"{first['key']} at t={first['step'] * STEP_S:.1f} s" if first else "last step"
    buf = io.BytesIO()
    Image.fromarray(FrameRenderer(layer, THUMB, title=route_id_of(row["route_id"])).render(frame, note)).save(buf, "PNG")
    return base64.b64encode(buf.getvalue()).decode("ascii")


def _gate_section(a: RunView, b: RunView, filtered: bool) -> tuple[str, str | None]:
    """The gate's verdict of NEW (b) against BASE (a), as HTML and as the verdict (None: no verdict)."""
    if filtered:
        return ('<h2>Gate</h2><p class="note" id="gate-verdict" data-verdict="none">No gate verdict: the gate decides '
                'on every route the two folders share, and --types/--abilities select a part of them.</p>', None)
    from caad_sim.runner.gate import gate

    try:
        g = gate(a.folder, b.folder)
    except SpecError as e:
        return f'<h2>Gate</h2><p class="note" id="gate-verdict" data-verdict="none">No gate verdict: {_e(e)}</p>', None
    d = g["driving_score"]
    reasons = "".join(f"<li>{_e(r)}</li>" for r in g["reasons"]) or "<li>no regression found</li>"
    return (f'<h2>Gate: (2) against (1)</h2><p class="verdict {_e(g["verdict"])}" id="gate-verdict" '
            f'data-verdict="{_e(g["verdict"])}">Gate: <b>{_e(g["verdict"])}</b> &mdash; ΔDS {d["delta"]:+.2f}, '
            f'{g["confidence"]:.0%} interval [{d["ci_low"]:+.2f}, {d["ci_high"]:+.2f}] over {g["routes"]} routes '
            f'× {g["reps"]} repetition(s)</p><ul>{reasons}</ul>', g["verdict"])


def build_report(folders: list[str | Path], out: str | Path, types: str | None = None, abilities: str | None = None,
                 thumbnails: bool = True, progress: bool = False) -> dict:
    """Write the page to `out`; returns what it shows (the runs' summaries, the gate verdict)."""
    from caad_sim import logs
    from caad_sim.scenario.abilities import ABILITIES, type_filter

    if not folders:
        raise SpecError("report", "RESULTS", "one or more results folders")
    out = Path(out)
    if out.suffix.lower() not in (".html", ".htm"):
        raise SpecError(out, "--out", "a file name ending in .html", out.name)
    wanted = type_filter(types, abilities)
    runs = [load_run(f, wanted) for f in folders]
    labels = [r.label for r in runs]
    if len(set(labels)) < len(labels):
        labels = [f"{k + 1}. {lab}" for k, lab in enumerate(labels)]
    # headline, charts
    head_rows = [[_e(name)] + [f'<span id="{key}-{k}">{_e(_fmt(r.summary[key]))}</span>' for k, r in enumerate(runs)]
                 for key, name in HEADLINE_LABELS.items()]
    head_rows.append(["Routes scored"] + [f'{r.summary["routes_evaluated"]} of {r.summary["routes_total"]}' for r in runs])
    charts = [bar_chart("Driving Score and Success Rate", ["Driving Score", "Success Rate (%)"],
                        [(lab, [r.summary["driving_score"], r.summary["success_rate"]]) for lab, r in zip(labels, runs)],
                        chart_id="chart-headline"),
              bar_chart("Abilities (success %)", list(ABILITIES),
                        [(lab, [r.summary["abilities"].get(a) for a in ABILITIES]) for lab, r in zip(labels, runs)],
                        chart_id="chart-abilities")]
    # per type
    types_seen = sorted({t for r in runs for t in r.summary["per_type"]})
    type_rows = []
    for t in types_seen:
        row = [_e(t)]
        for r in runs:
            v = r.summary["per_type"].get(t)
            row += [str(v["routes"]), _fmt(v["driving_score"]), _fmt(v["success_rate"], 0)] if v else ["", "", ""]
        type_rows.append(row)
    type_header = ["type"] + [h for k in range(len(runs)) for h in (f"routes ({k + 1})", f"DS ({k + 1})", f"SR % ({k + 1})")]
    # per route
    names = list(runs[0].records)
    names += [n for r in runs[1:] for n in r.records if n not in names]
    failed = [n for n in names if any(n in r.per_route and not r.per_route[n]["success"] for r in runs)]
    thumbs: dict[tuple[int, str], str] = {}
    if thumbnails:
        jobs = [(k, n) for n in failed for k, r in enumerate(runs) if n in r.per_route and not r.per_route[n]["success"]
                and (r.folder / f"{n}.rrd").is_file()]
        with logs.progress(progress, total=len(jobs), unit="thumbnail", desc="report") as bar:
            for k, n in jobs:
                got = _thumbnail(runs[k].folder / f"{n}.rrd", runs[k].per_route[n])
                if got:
                    thumbs[(k, n)] = got
                if bar:
                    bar.update(1)
    base = out.resolve().parent
    route_rows = []
    for n in names:
        first = next(r.per_route[n] for r in runs if n in r.per_route)
        row = [_e(route_id_of(n)) + (f" rep{n.rsplit('_rep', 1)[1]}" if not n.endswith("_rep0") else ""),
               _e(first["scenario_type"])]
        for k, r in enumerate(runs):
            p = r.per_route.get(n)
            if p is None:
                row += ["", "", "", ""]
                continue
            rrd = r.folder / f"{n}.rrd"
            replay = f"caad-sim replay {r.folder} --route {route_id_of(n)}"
            link = (f'<a href="{_e(Path(os.path.relpath(rrd.resolve(), base)).as_posix())}" title="{_e(replay)}">'
                    f'{_e(rrd.name)}</a>' if rrd.is_file() else "")
            thumb = thumbs.get((k, n))
            img = (f'<br><img class="thumb" alt="{_e(n)} at its first infraction" width="{THUMB[0] // 2}" '
                   f'height="{THUMB[1] // 2}" src="data:image/png;base64,{thumb}">') if thumb else ""
            row += [_fmt(p["score_composed"]), _e(p["status"]) + ("" if p["success"] else ' <span class="bad">✗</span>'),
                    _infractions_html(p), link + img]
        route_rows.append(row)
    route_header = ["route", "type"] + [h for k in range(len(runs)) for h in
                                        (f"DS ({k + 1})", f"status ({k + 1})", f"infractions ({k + 1})", f"recording ({k + 1})")]
    numeric_route = {2 + 4 * k for k in range(len(runs))}
    gate_html, verdict = _gate_section(runs[0], runs[1], wanted is not None) if len(runs) == 2 else ("", None)
    selection = ", ".join(x for x in (types and f"types {types}", abilities and f"abilities {abilities}") if x)
    legend = "".join(f'<li><span class="sw" style="background:{PALETTE[k % len(PALETTE)]}"></span>({k + 1}) {_e(lab)}: '
                     f'route set <code>{_e(r.run.get("route_set", "?"))}</code>, seed {_e(r.run.get("seed", "?"))}, '
                     f'{_e(r.run.get("reps", 1))} repetition(s), folder <code>{_e(r.folder)}</code></li>'
                     for k, (lab, r) in enumerate(zip(labels, runs)))
    page = PAGE.format(
        title=_e("caad-sim report: " + " vs ".join(r.label for r in runs)), version=_e(__version__), legend=legend,
        selection=f'<p class="note">Only the routes of {_e(selection)}, scored as a run of their own.</p>' if selection else "",
        headline=_table("headline", ["", *[f"({k + 1})" for k in range(len(runs))]], head_rows, set(range(1, len(runs) + 1))),
        charts="".join(charts), gate=gate_html,
        types=_table("per-type", type_header, type_rows, set(range(1, len(type_header)))),
        routes=_table("per-route", route_header, route_rows, numeric_route),
        failed=len(failed), thumbs=len(thumbs), script=SCRIPT, style=STYLE)
    from caad_sim.atomic import write_text_atomic

    out.parent.mkdir(parents=True, exist_ok=True)
    write_text_atomic(out, page)
    return {"out": str(out), "runs": [{"folder": str(r.folder), "label": lab, "summary": r.summary}
                                      for lab, r in zip(labels, runs)],
            "thumbnails": len(thumbs), "failed_routes": len(failed), "gate_verdict": verdict}


STYLE = """
body{font:14px/1.45 system-ui,-apple-system,Segoe UI,Roboto,sans-serif;margin:24px auto;max-width:1280px;color:#222;padding:0 16px}
h1{font-size:22px;margin-bottom:4px} h2{font-size:17px;margin-top:28px;border-bottom:1px solid #ddd;padding-bottom:4px}
table{border-collapse:collapse;margin:8px 0;font-size:13px} th,td{border:1px solid #ddd;padding:3px 7px;vertical-align:top}
th{background:#f3f3f3;cursor:pointer;user-select:none;white-space:nowrap} th.sorted-asc::after{content:" ▲"}
th.sorted-desc::after{content:" ▼"} td.num,th.num{text-align:right} tr:nth-child(even) td{background:#fafafa}
code{font-size:12px;background:#f1f1f1;padding:0 3px;border-radius:3px} .t{color:#777;font-size:12px}
.bad{color:#c62828;font-weight:bold} .note{color:#555} .chart{margin:6px 18px 6px 0;background:#fff}
.charts{display:flex;flex-wrap:wrap} .ct{font-weight:600;font-size:13px} .ax{font-size:11px;fill:#444}
.val{font-size:10px;fill:#333} .grid{stroke:#e5e5e5} .thumb{margin-top:4px;border:1px solid #ccc;border-radius:3px}
.verdict{font-size:16px;padding:6px 10px;border-radius:4px;display:inline-block} .verdict.pass{background:#e3f4e1}
.verdict.regression{background:#fbe3e3} .verdict.inconclusive{background:#fff4d6}
.sw{display:inline-block;width:11px;height:11px;margin-right:5px;vertical-align:-1px} ul.legend{list-style:none;padding-left:0}
#filter{padding:4px 8px;width:320px;margin:6px 0}
"""

SCRIPT = """
(function () {
  "use strict";
  function cellValue(row, i) {
    var text = row.cells[i] ? row.cells[i].textContent.trim() : "";
    var num = parseFloat(text);
    return isNaN(num) || !/^[-+]?[0-9.]/.test(text) ? text.toLowerCase() : num;
  }
  document.querySelectorAll("table.sortable").forEach(function (table) {
    table.querySelectorAll("th").forEach(function (th, i) {
      th.addEventListener("click", function () {
        var asc = !th.classList.contains("sorted-asc");
        table.querySelectorAll("th").forEach(function (h) { h.classList.remove("sorted-asc", "sorted-desc"); });
        th.classList.add(asc ? "sorted-asc" : "sorted-desc");
        var body = table.tBodies[0];
        var rows = Array.prototype.slice.call(body.rows);
        rows.sort(function (a, b) {
          var x = cellValue(a, i), y = cellValue(b, i);
          return (x < y ? -1 : x > y ? 1 : 0) * (asc ? 1 : -1);
        });
        rows.forEach(function (r) { body.appendChild(r); });
      });
    });
  });
  var box = document.getElementById("filter");
  box.addEventListener("input", function () {
    var q = box.value.toLowerCase();
    var shown = 0;
    Array.prototype.forEach.call(document.getElementById("per-route").tBodies[0].rows, function (r) {
      var keep = r.textContent.toLowerCase().indexOf(q) >= 0;
      r.style.display = keep ? "" : "none";
      shown += keep ? 1 : 0;
    });
    document.getElementById("shown").textContent = String(shown);
  });
  document.getElementById("shown").textContent = String(document.getElementById("per-route").tBodies[0].rows.length);
})();
"""

PAGE = """<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><meta name="viewport" content="width=device-width, initial-scale=1">
<meta http-equiv="Content-Security-Policy" content="default-src 'none'; img-src data:; style-src 'unsafe-inline'; script-src 'unsafe-inline'">
<title>{title}</title><style>{style}</style></head>
<body>
<h1>{title}</h1>
<p class="note">Bench2Drive's protocol on caad-sim {version}: Driving Score, Success Rate, Efficiency, Comfortness and the
five abilities, re-derived from each folder's records.</p>
<ul class="legend">{legend}</ul>
{selection}
<h2>Headline</h2>
{headline}
<div class="charts">{charts}</div>
{gate}
<h2>Per scenario type</h2>
{types}
<h2>Per route</h2>
<p class="note">{failed} route(s) failed in at least one run; {thumbs} top-down thumbnail(s) at the first infraction
(from the recordings of <code>caad-sim run --rerun</code>). Click a header to sort.</p>
<input id="filter" type="search" placeholder="filter routes: id, type, infraction..." aria-label="filter routes">
<span class="note"><span id="shown"></span> shown</span>
{routes}
<script>{script}</script>
</body></html>
"""
