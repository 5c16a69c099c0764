"""caad-sim from Python (a notebook, a training script): the same runs, comparisons and gates as
the command line, returning typed results instead of printing them (docs/api.md).

    import caad_sim
    result = caad_sim.run(routes="smoke", policy="idm", jobs=2)
    result.driving_score, result.summary["abilities"], result.folder

A policy is named as on the command line, or given as a factory (a function or class) defined at
the top level of an importable module: every worker process imports and builds it itself, so it
never has to be pickled. An already built policy object cannot cross into a worker process."""

from __future__ import annotations

import inspect
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from caad_sim.core.errors import SpecError

if TYPE_CHECKING:
    from caad_sim.metrics.record import RouteRecord
    from caad_sim.viz.recorder import Recording


@dataclass(frozen=True)
class RunResult:
    """A finished run: its results folder, its summary (summary.json) and its route records
    (the leaderboard's checkpoint.json records)."""

    folder: Path
    summary: dict
    records: list[RouteRecord]

    @property
    def driving_score(self) -> float:
        return float(self.summary["driving_score"])

    @property
    def success_rate(self) -> float:
        return float(self.summary["success_rate"])

    @property
    def abilities(self) -> dict[str, float | None]:
        return dict(self.summary["abilities"])


def policy_reference(policy) -> str:
    """The reference a worker builds `policy` from: a name as is, or an importable factory's
    `module:qualname`."""
    if isinstance(policy, str):
        return policy
    if inspect.isfunction(policy) or inspect.isclass(policy):
        module, name = getattr(policy, "__module__", None), getattr(policy, "__qualname__", "")
        if module and module != "__main__" and "<" not in name and "." not in name:
            return f"{module}:{name}"
        raise SpecError("policy", "policy", "a factory defined at the top level of an importable module (worker "
                        "processes import it by name; one defined in __main__, a notebook cell or a function cannot "
                        "be): move it to a .py file on the path", f"{module}.{name}")
    raise SpecError("policy", "policy", "a policy name, a 'module:factory' string, or a factory function or class "
                    "(a built policy object cannot cross into the worker processes)", type(policy).__name__)


def run(routes: str = "mini54", policy="expert", *, out: str | Path | None = None, jobs: int | None = None,
        seed: int = 0, reps: int = 1, route_ids: list[str] | None = None, types: str | None = None,
        abilities: str | None = None, checkpoint: str | None = None, backend: str | None = None,
        controller: str | None = None, resume: bool = False, rerun: bool = False, progress: bool = False) -> RunResult:
    """`caad-sim run` as a function. Bad input raises SpecError (its message is the CLI's one line)."""
    from caad_sim import usable_cpus
    from caad_sim.backends.registry import DEFAULT_ENGINE
    from caad_sim.runner.executor import DEFAULT_CONTROLLER, default_out, run_routes, selected_route_ids
    from caad_sim.runner.readback import CHECKPOINT, checkpoint_records, read_json
    from caad_sim.scenario.spec import load_route_set

    recording: Recording | None = None  # the Rerun recorder the runner is handed; it imports no viewer itself
    if rerun:
        from caad_sim.viz.recorder import RERUN as recording
    ref = policy_reference(policy)
    route_set = load_route_set(routes)
    ids = selected_route_ids(route_set, route_ids, types, abilities)
    folder = Path(out) if out is not None else default_out(route_set.name, ref, seed)
    summary = run_routes(route_set, ref, str(folder), jobs=jobs or usable_cpus(), seed=seed, backend=backend or DEFAULT_ENGINE,
                         resume=resume, route_ids=ids, progress=progress, rerun=recording, checkpoint=checkpoint,
                         reps=reps, controller=controller or DEFAULT_CONTROLLER)
    records = checkpoint_records(read_json(folder / CHECKPOINT, "checkpoint"), folder / CHECKPOINT)
    return RunResult(folder, summary, records)


def compare(base: str | Path | RunResult, new: str | Path | RunResult) -> dict:
    """`caad-sim compare BASE NEW`: the two runs route by route (runner/compare.py's dict)."""
    from caad_sim.runner.compare import compare as _compare

    return _compare(_folder(base), _folder(new))


def gate(base: str | Path | RunResult, new: str | Path | RunResult, **settings) -> dict:
    """`caad-sim compare BASE NEW --gate`: the verdict ("pass", "regression" or "inconclusive")
    under "verdict", with its reasons; `settings` are the gate's (ds_margin, confidence, ...)."""
    from caad_sim.runner.gate import gate as _gate
    from caad_sim.runner.gate import load_config

    return _gate(_folder(base), _folder(new), load_config(None, settings))


def pdms(routes: str = "mini54", policy="caad", *, out: str | Path | None = None, frames: str | Path | None = None,
         jobs: int | None = None, seed: int = 0, route_ids: list[str] | None = None, checkpoint: str | None = None,
         progress: bool = False) -> dict:
    """`caad-sim pdms`: NAVSIM's open-loop PDM Score on the expert's logged frames (pdms.json's
    dict: "overall", "per_type", "per_route")."""
    from caad_sim import usable_cpus
    from caad_sim.runner.openloop import default_paths, run_pdms
    from caad_sim.scenario.spec import load_route_set

    ref = policy_reference(policy)
    route_set = load_route_set(routes)
    if route_ids:
        route_set = route_set.subset(route_ids)
    out_d, frames_d = default_paths(route_set.name, ref, seed)
    return run_pdms(route_set, ref, Path(out or out_d), Path(frames or frames_d), checkpoint=checkpoint,
                    jobs=jobs or usable_cpus(), run_seed=seed, progress=progress)


def report(*results: str | Path | RunResult, out: str | Path, types: str | None = None,
           abilities: str | None = None, thumbnails: bool = True) -> dict:
    """`caad-sim report`: one self-contained HTML page of the runs (docs/report.md); returns what
    it shows (each run's summary, the gate's verdict of two)."""
    from caad_sim.viz.report import build_report

    return build_report([_folder(r) for r in results], out, types=types, abilities=abilities, thumbnails=thumbnails)


def _folder(x) -> Path:
    return x.folder if isinstance(x, RunResult) else Path(x)
