"""Mean and spread over run seeds of several results folders, as a Markdown table.

    python tools/seeds_table.py caad=results/mini54_caad_seed{0,1,2} idm=results/mini54_idm_seed{0,1,2}

Each argument is NAME=FOLDER (repeat a name for each seed); rows are DS, SR, Efficiency,
Comfortness, the five abilities and their mean, as mean ± sample standard deviation (n seeds)."""

from __future__ import annotations

import json
import statistics
import sys
from pathlib import Path

ROWS = [("Driving Score", "driving_score"), ("Success Rate (%)", "success_rate"), ("Efficiency", "efficiency"),
        ("Comfortness (B2D)", "comfortness")]


def values(summary: dict) -> dict[str, float]:
    out = {label: summary[key] for label, key in ROWS}
    out.update(summary["abilities"])
    return out


def main(argv: list[str]) -> int:
    groups: dict[str, list[dict]] = {}
    for arg in argv:
        name, _, folder = arg.partition("=")
        groups.setdefault(name, []).append(values(json.loads((Path(folder) / "summary.json").read_text())))
    names = list(groups)
    metrics = list(next(iter(groups.values()))[0])
    print("| metric | " + " | ".join(f"{n} (n={len(groups[n])})" for n in names) + " |")
    print("|---|" + "---:|" * len(names))
    for m in metrics:
        cells = []
        for n in names:
            v = [g[m] for g in groups[n] if g[m] is not None]
            sd = statistics.stdev(v) if len(v) > 1 else 0.0
            cells.append(f"{statistics.mean(v):.2f} ± {sd:.2f}" if v else "n/a")
        print(f"| {m} | " + " | ".join(cells) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
