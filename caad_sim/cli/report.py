"""`caad-sim report`: one self-contained HTML page of one or more results folders."""

from __future__ import annotations

import sys
from pathlib import Path

from caad_sim.cli.common import _selection_options


def cmd_report(args) -> int:
    from caad_sim.viz.report import build_report

    out = args.out or str(Path(args.results[0]) / "report.html")
    got = build_report(args.results, out, types=args.types, abilities=args.abilities,
                       thumbnails=not args.no_thumbnails, progress=not args.quiet)
    verdict = f", gate: {got['gate_verdict']}" if got["gate_verdict"] else ""
    print(f"caad-sim: {got['out']} ({len(got['runs'])} run(s), {got['failed_routes']} failed route(s), "
          f"{got['thumbnails']} thumbnail(s){verdict})", file=sys.stderr)
    return 0


def add(sub) -> None:
    rep = sub.add_parser("report", help="one self-contained HTML page of one or more results folders",
                         description="Write one self-contained HTML page (no network, no files beside it) for a run "
                                     "or a comparison of runs: the headline numbers, DS/SR and the five abilities as "
                                     "charts, per-type and per-route tables with each route's infractions, the gate "
                                     "verdict of two runs (the second against the first), links to the recordings and "
                                     "a top-down thumbnail of each failed route at its first infraction (from the "
                                     "recordings of `caad-sim run --rerun`).")
    rep.add_argument("results", nargs="+", metavar="RESULTS", help="results folders; with two, the second is gated "
                                                                    "against the first")
    rep.add_argument("--out", metavar="FILE.html", help="where to write the page (default: RESULTS/report.html of "
                                                         "the first folder)")
    _selection_options(rep, "show only the routes of these scenario types, scored as a run of their own",
                       "show only the routes that test these abilities")
    rep.add_argument("--no-thumbnails", action="store_true", help="no top-down pictures (faster on large runs)")
    rep.add_argument("--quiet", action="store_true", help="no progress bar")
    rep.set_defaults(func=cmd_report)

