"""The TraCI subset named in core/engine.py is the real contract: the actors call nothing else,
libsumo answers all of it, and the highway-env engine answers the part its scenario types use."""

import inspect
import re
import typing
from pathlib import Path

import libsumo
import pytest

import caad_sim.core.engine as base
from caad_sim.backends.highway.traci import HighwayTraci
from caad_sim.backends.registry import ENGINES, make_backend
from caad_sim.core.errors import SpecError

PACKAGE = Path(base.__file__).parents[1]
SPEAKERS = [*(PACKAGE / "actors").glob("*.py"), *(PACKAGE / "backends" / "sumo").glob("*.py")]


def calls_of(protocol) -> dict[str, set[str]]:
    """domain -> method names declared for it (simulationStep and close under '')."""
    out = {"": {n for n in ("simulationStep", "close") if hasattr(protocol, n)}}
    for domain, proto in typing.get_type_hints(protocol).items():
        out[domain] = {n for klass in proto.__mro__ if klass.__module__ == base.__name__
                       for n, v in vars(klass).items() if callable(v) and not n.startswith("_")}
    return out


def used_calls() -> set[tuple[str, str]]:
    """Every TraCI call written in the scenario actors and the SUMO backend."""
    used = set()
    for path in SPEAKERS:
        src = path.read_text()
        used |= set(re.findall(r"\bls\.(vehicle|route|vehicletype|lane|simulation|person|edge|trafficlight)\.(\w+)\(", src))
        used |= {("trafficlight", m) for m in re.findall(r"\btl\.(\w+)\(", src)}  # tl = ls.trafficlight
        used |= {("", m) for m in re.findall(r"\bls\.(simulationStep|close)\(", src)}
    return used


def test_the_actors_call_only_what_the_contract_names():
    declared = calls_of(base.JunctionTraci)
    missing = sorted(f"{d}.{m}" for d, m in used_calls() if m not in declared.get(d, set()))
    assert len(used_calls()) > 30  # the scan found the calls
    assert not missing, f"called but not declared in core/engine.py: {missing}"


def test_libsumo_answers_the_whole_contract():
    for domain, names in calls_of(base.JunctionTraci).items():
        target = getattr(libsumo, domain) if domain else libsumo
        assert all(callable(getattr(target, n, None)) for n in names), (domain, names)


@pytest.mark.parametrize("domain", sorted(calls_of(base.TraciEngine)))
def test_the_highway_engine_answers_the_core_contract(domain):
    # the domains are attributes set in __init__; their classes are read off the module
    domains = {"vehicle": "_VehicleDomain", "route": "_RouteDomain", "vehicletype": "_VTypeDomain",
               "lane": "_LaneDomain", "simulation": "_SimulationDomain", "person": "_PersonDomain"}
    import caad_sim.backends.highway.traci as hw

    target = getattr(hw, domains[domain]) if domain else HighwayTraci
    proto = typing.get_type_hints(base.TraciEngine).get(domain)
    for name in calls_of(base.TraciEngine)[domain]:
        impl = getattr(target, name, None)
        assert callable(impl), f"highway engine lacks {domain}.{name}"
        if proto is None:
            continue
        # every positional argument the contract passes has a place in the implementation
        want = [p for p in inspect.signature(getattr(proto, name)).parameters.values()
                if p.default is inspect.Parameter.empty and p.name != "self"]
        got = inspect.signature(impl).parameters.values()
        takes_more = any(p.kind is inspect.Parameter.VAR_POSITIONAL for p in got)
        positional = [p for p in got if p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD) and p.name != "self"]
        assert takes_more or len(positional) >= len(want), f"{domain}.{name}: {len(positional)} < {len(want)} arguments"


@pytest.mark.engine
def test_sumo_keeps_no_demand_file_once_it_has_read_it(tmp_path, monkeypatch):
    """A worker that is killed mid-route (a timeout, a crash) must not leave its files in /tmp."""
    import tempfile

    from caad_sim.backends.sumo import SumoBackend
    from caad_sim.scenario.builder import build_scenario
    from caad_sim.scenario.spec import load_route_set

    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))
    entry = next(e for e in load_route_set("smoke").routes if e.id == "2084")
    backend = SumoBackend()
    try:
        _, _, scene = backend.reset(build_scenario(entry), 0)
        assert not list(tmp_path.iterdir())
        for _ in range(50):  # the traffic flows on without the file
            scene = backend.step(scene.ego)
        assert len(scene.agents) > 0 and not list(tmp_path.iterdir())
    finally:
        backend.close()


@pytest.mark.parametrize("name", list(ENGINES))
def test_every_registered_engine_builds_a_backend_of_its_name(name):
    # the registry is what the runner, --backend and `list scenarios` read: an entry must build
    backend = make_backend(name)
    try:
        assert backend.name == name
        assert all(callable(getattr(backend, m, None)) for m in ("reset", "step", "close"))
    finally:
        backend.close()


def test_an_unknown_engine_is_bad_input_naming_the_known_ones():
    with pytest.raises(SpecError) as e:
        make_backend("carla")
    assert "--backend" in str(e.value) and all(n in str(e.value) for n in ENGINES)
