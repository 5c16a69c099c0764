"""What every command shares: exit codes, argument types, the one-line error, the selection options and
the summary a run prints."""

from __future__ import annotations

import argparse
import sys

from caad_sim import usable_cpus

EXIT_BAD_INPUT = 2
EXIT_INTERRUPTED = 130  # Ctrl-C
EXIT_TERMINATED = 143  # SIGTERM


def _seconds(text: str) -> float:
    import math

    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number of seconds, got {text!r}") from None
    if not math.isfinite(v) or v < 0 or v > MAX_TIMEOUT_S:
        raise argparse.ArgumentTypeError(f"expected a number of seconds from 0 to {MAX_TIMEOUT_S:g}, got {text!r}")
    return v


MAX_TIMEOUT_S = 7 * 24 * 3600.0  # a week: past ~24.8 days the OS's poll timeout overflows


def _positive(text: str, most: int | None = None) -> int:
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number >= 1, got {text!r}") from None
    if v < 1 or (most is not None and v > most):
        span = f"from 1 to {most}" if most is not None else ">= 1"
        raise argparse.ArgumentTypeError(f"expected a whole number {span}, got {text!r}")
    return v


def _at_most(most: int):
    def parse(text: str) -> int:
        return _positive(text, most)
    return parse


MAX_REPS = 1000
DEFAULT_JOBS = usable_cpus()


def _error(msg: str) -> int:
    print(f"caad-sim: error: {msg}", file=sys.stderr)
    return EXIT_BAD_INPUT

def _selection_options(parser, types_help: str, abilities_help: str) -> None:
    parser.add_argument("--types", metavar="T1,T2", help=f"{types_help} (`caad-sim list scenarios`)")
    parser.add_argument("--abilities", metavar="A1,A2", help=f"{abilities_help} (Overtaking, Merging, "
                        "Emergency_Brake, Give_Way, Traffic_Signs)")

def format_summary(s: dict, out: str) -> str:
    fmt = lambda v: "  n/a" if v is None else f"{v:6.2f}"  # noqa: E731
    spread = (s.get("repetitions") or {}).get("spread", {})

    def sd(key: str | None, ability: str | None = None) -> str:  # "± std over repetitions", when there are several
        v = spread.get("abilities", {}).get(ability) if ability else spread.get(key)
        return f"  ± {v['std']:.2f}" if v else ""

    reps = s.get("repetitions", {}).get("reps")
    rows = [
        f"\nResults in {out}  ({s['routes_evaluated']}/{s['routes_total']} route runs"
        + (f", {reps} repetitions: mean ± std over them)" if reps else ")"),
        f"  Driving Score        {fmt(s['driving_score'])}{sd('driving_score')}",
        f"  Success Rate (%)     {fmt(s['success_rate'])}{sd('success_rate')}",
        f"  Efficiency           {fmt(s['efficiency'])}{sd('efficiency')}",
        f"  Comfortness (B2D)    {fmt(s['comfortness'])}{sd('comfortness')}",
        f"  Comfortness (corr.)  {fmt(s['comfortness_corrected'])}{sd('comfortness_corrected')}",
    ]
    rows += [f"  {k:<20} {fmt(v)}{sd(None, k)}" for k, v in s["abilities"].items()]
    rows.append("\n  per type                                      routes     DS     SR")
    for t, v in s["per_type"].items():
        rows.append(f"  {t:<44} {v['routes']:>4} {fmt(v['driving_score'])} {fmt(v['success_rate'])}")
    return "\n".join(rows)
