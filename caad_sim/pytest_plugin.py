"""The regression gate as test results, for teams whose CI is a pytest run (a `pytest11` plugin).

    pytest --caad-policy caad --caad-checkpoint ckpt/new --caad-baseline results/base --caad-routes smoke

runs the baseline's routes (its route ids, seed, repetitions and engine) with the new policy, gates
it against the baseline (caad_sim.runner.gate) and reports one test per gate question: the Driving
Score, each ability, each route. The session ends as `caad-sim compare --gate` does: 0 pass, 1
regression, 3 inconclusive (the Driving Score's test fails with "not enough evidence"). Without
--caad-policy the plugin adds nothing."""

from __future__ import annotations

import tempfile
from pathlib import Path

import pytest

_RESULT = pytest.StashKey[dict]()


def pytest_addoption(parser) -> None:
    g = parser.getgroup("caad-sim", "closed-loop regression gate (caad-sim)")
    g.addoption("--caad-policy", metavar="REF", help="the policy to gate (as `caad-sim run --policy`)")
    g.addoption("--caad-checkpoint", metavar="DIR", help="its checkpoint folder (as `caad-sim run --checkpoint`)")
    g.addoption("--caad-baseline", metavar="RESULTS", help="the baseline results folder (`caad-sim run` output)")
    g.addoption("--caad-routes", metavar="NAME|FILE", help="the route set; must be the baseline's")
    g.addoption("--caad-out", metavar="DIR", help="results folder for the new run (default: a fresh temporary one)")
    g.addoption("--caad-jobs", type=int, default=None, metavar="N", help="worker processes (default: one per core)")
    g.addoption("--caad-gate-config", metavar="FILE.yaml", help="gate thresholds (see `caad-sim compare --gate`)")


def _baseline(config) -> tuple[dict, list[str], list[str]]:
    """The baseline's run settings, its route ids and the abilities its routes test."""
    from caad_sim.runner.gate import RunFolder
    from caad_sim.scenario.abilities import ABILITIES

    base = RunFolder(config.getoption("caad_baseline"))
    tested = {a for per in base.abilities.values() for a in per}
    abilities = [a for a in ABILITIES if a in tested]
    return base.settings, list(dict.fromkeys(base.settings["route_ids"])), abilities


def pytest_collection_modifyitems(session, config, items) -> None:
    if not config.getoption("caad_policy"):
        return
    from caad_sim.core.errors import SpecError

    if not config.getoption("caad_baseline") or not config.getoption("caad_routes"):
        raise pytest.UsageError("--caad-policy needs --caad-baseline RESULTS and --caad-routes NAME|FILE")
    try:
        _, routes, abilities = _baseline(config)
    except SpecError as e:
        raise pytest.UsageError(f"--caad-baseline: {e}") from None
    _check_policy_ref(config.getoption("caad_policy"))
    parent = GateCollector.from_parent(session, name="caad-gate")
    items.append(GateItem.from_parent(parent, name="driving_score", question=("ds", None)))
    items += [GateItem.from_parent(parent, name=f"ability[{a}]", question=("ability", a)) for a in abilities]
    items += [GateItem.from_parent(parent, name=f"route[{r}]", question=("route", r)) for r in routes]


def _check_policy_ref(ref: str) -> None:
    """A policy that cannot be found or imported is one usage error, not a failure per gate test."""
    from caad_sim.core.errors import SpecError
    from caad_sim.policies import registry

    try:
        registry.check_reference(ref)
        if registry.FACTORY_REF.match(ref):
            registry._factory(ref)  # the import the user asked for; its factory runs later, in a worker
    except SpecError as e:
        raise pytest.UsageError(f"--caad-policy: {e}") from None


@pytest.fixture
def caad_run(request) -> dict:
    """The gated run for a team's own asserts: {"summary": its summary.json, "gate": the gate's
    result, "folder": its results folder}. The run is the one the gate's tests use (made once)."""
    import json

    if not request.config.getoption("caad_policy"):
        raise pytest.UsageError("the caad_run fixture needs --caad-policy, --caad-baseline and --caad-routes")
    g = _gate(request.config)
    folder = Path(g["new_folder"])
    return {"summary": json.loads((folder / "summary.json").read_text()), "gate": g, "folder": folder}


def _gate(config) -> dict:
    """Run the new policy on the baseline's routes once, and gate it."""
    if _RESULT in config.stash:
        return config.stash[_RESULT]
    from caad_sim import usable_cpus
    from caad_sim.runner.executor import run_routes
    from caad_sim.runner.gate import gate, load_config
    from caad_sim.scenario.spec import load_route_set

    base = config.getoption("caad_baseline")
    settings, route_ids, _ = _baseline(config)
    route_set = load_route_set(config.getoption("caad_routes"))
    out = config.getoption("caad_out") or tempfile.mkdtemp(prefix="caad-sim-gate-")
    jobs = config.getoption("caad_jobs") or usable_cpus()
    run_routes(route_set, config.getoption("caad_policy"), out, jobs=jobs,
               seed=settings["seed"], backend=settings["backend"], route_ids=route_ids, progress=False,
               checkpoint=config.getoption("caad_checkpoint"), reps=settings["reps"] or 1,
               controller=settings["controller"])
    result = {**gate(base, out, load_config(config.getoption("caad_gate_config"), {})), "new_folder": str(out)}
    config.stash[_RESULT] = result
    return result


class GateFailure(Exception):
    pass


class GateCollector(pytest.Collector):
    """The parent of the gate's tests (node ids `caad-gate::...`); they are added, not collected."""

    def collect(self):
        return []


class GateItem(pytest.Item):
    def __init__(self, *, question: tuple[str, str | None], **kw):
        super().__init__(**kw)
        self.question = question

    def runtest(self) -> None:
        from caad_sim.core.errors import SpecError

        try:
            g = _gate(self.config)
        except SpecError as e:  # the new run does not pair with the baseline: bad input, said once per test
            raise GateFailure(str(e)) from None
        kind, key = self.question
        if kind == "ds":
            reason = next((r for r in g["reasons"] if r.startswith("ΔDS")), None)
            if reason:
                raise GateFailure(reason)
        elif kind == "ability":
            a = g["abilities"].get(key)
            if a and a["regression"]:
                raise GateFailure(f"{key} success {a['success_base']:.1f}% -> {a['success_new']:.1f}% "
                                  f"(p = {a['p_drop']:.4f}); worse on routes {', '.join(a['routes_worse'])}")
        else:
            runs = [w for w in g["worse"] if w["route_id"] == key]
            limit = g["config"]["max_worse_routes"]
            if runs and limit is not None and len(g["worse"]) > limit:
                raise GateFailure("; ".join(f"rep {w['rep']}: {w['status_base']} -> {w['status_new']}"
                                            + (f" ({w['recording_new']})" if w["recording_new"] else "") for w in runs))

    def repr_failure(self, excinfo, style=None):
        if isinstance(excinfo.value, GateFailure):
            return f"caad-sim gate: {excinfo.value}"
        return super().repr_failure(excinfo, style)

    def reportinfo(self):
        return Path(self.config.getoption("caad_baseline")), None, f"caad-gate::{self.name}"


def pytest_sessionfinish(session, exitstatus) -> None:
    # inconclusive fails exactly one test, the Driving Score's: the session says which failure it is
    g = session.config.stash.get(_RESULT, None)
    if g is not None and g["verdict"] == "inconclusive" and exitstatus == pytest.ExitCode.TESTS_FAILED \
            and session.testsfailed == 1:
        from caad_sim.runner.gate import EXIT_INCONCLUSIVE

        session.exitstatus = EXIT_INCONCLUSIVE


def pytest_terminal_summary(terminalreporter, exitstatus, config) -> None:
    if _RESULT in config.stash:
        from caad_sim.runner.gate import gate_markdown

        terminalreporter.write_sep("=", "caad-sim gate")
        terminalreporter.write_line(gate_markdown(config.stash[_RESULT]))
