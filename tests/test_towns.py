"""Roads carla (scenario/towns.py): routes laid on their CARLA town's own net, from the shipped maps
and waypoints, on the real engine where a test runs a route."""

import dataclasses
import gzip
import json
import subprocess
import sys

import numpy as np
import pytest
from procs import one_error_line

from caad_sim.geometry.polyline import Polyline
from caad_sim.scenario import towns
from caad_sim.scenario.builder import build_scenario
from caad_sim.scenario.spec import load_route_set


def town_routes():
    return {e.id: e for e in load_route_set("bench220-towns").routes}


def on_carla(route_id):
    return dataclasses.replace(town_routes()[route_id], roads="carla")


def test_the_set_holds_every_bench220_route_of_the_public_towns_and_each_has_its_waypoints():
    public = [e.id for e in load_route_set("bench220").routes if e.town in towns.PUBLIC_TOWNS]
    assert list(town_routes()) == public and len(public) == 55
    geo = towns.route_geometries()
    assert sorted(geo) == sorted(public)
    assert all(geo[rid]["town"] == e.town and len(geo[rid]["wps"]) >= 10 for rid, e in town_routes().items())


def test_each_public_town_ships_as_opendrive_with_its_attribution():
    notice = (towns.town_map_path("Town01").parent / "NOTICE.md").read_text()
    for town in towns.PUBLIC_TOWNS:
        head = gzip.decompress(towns.town_map_path(town).read_bytes())[:2000].decode()
        assert "<OpenDRIVE" in head and f"{town}.xodr.gz" in notice, town


@pytest.mark.parametrize("town", towns.PUBLIC_TOWNS)
def test_a_waypoint_of_each_town_lands_on_the_lane_the_route_drives(town):
    """CARLA -> SUMO is (x + off_x, -y + off_y): each route's waypoints lie on a driving lane heading
    its way (the matcher finds one for nearly all), and the Route the engine drives passes through
    them. A frame without the flipped y, or the offset, lands them metres off every lane."""
    rows = [(rid, g) for rid, g in towns.route_geometries().items() if g["town"] == town]
    assert rows
    rid, geo = rows[0]
    net = towns.read_town(town)
    pts = towns.carla_to_sumo(net, geo["wps"])
    matched = towns.match_lanes(town, pts)
    on_lane = [m for m in matched if m is not None]
    assert len(on_lane) >= 0.85 * len(pts), f"{rid}: {len(on_lane)} of {len(pts)} waypoints on a lane"
    d = np.array([np.hypot(*(Polyline(np.array(lane.getShape())).interpolate(pos)[0] - p))
                  for (lane, pos), p in zip(on_lane, (p for p, m in zip(pts, matched) if m is not None))])
    # on the lane's centre line (the maps README: a median of 0.01-0.04 m), a few beside it at a lane's end
    assert np.median(d) < 0.2 and np.quantile(d, 0.9) < 1.0 and d.max() < 2.0, (rid, np.median(d), d.max())
    layout = build_scenario(on_carla(rid)).layout
    from caad_sim.backends.sumo.engine import load_network
    from caad_sim.backends.sumo.mapdata import build_route

    net2, map_data = load_network(layout.net_file)
    route, edges = build_route(net2, map_data, layout)
    near = [p for p, m in zip(pts, matched) if m is not None][: len(on_lane) * 9 // 10]  # the route ends near the last
    _, lateral = Polyline(route.points).project(np.array(near))
    assert np.abs(lateral).max() < 1.5, f"{rid}: the route passes {np.abs(lateral).max():.2f} m from a waypoint"
    # and the lanes it names are the town's own edges, not a template's
    assert set(edges) <= {e.getID() for e in net.getEdges()}


def test_the_junction_arms_are_named_from_the_egos_point_of_view():
    """Route 28099 turns left at a signalised Town04 junction: its exit is on the ego's left, the
    approach it comes from is behind it, and every named arm is a chain that ends (an approach) or
    starts (an exit) at the junction itself."""
    layout = build_scenario(on_carla("28099")).layout
    net = towns.read_town("Town04")
    roles, node = layout.meta["edge_roles"], layout.junction
    assert node and net.getNode(node).getType() == "traffic_light"
    for name, chain in roles.items():
        if name.endswith("_in"):
            assert net.getEdge(chain[-1]).getToNode().getID() == node, name
        elif name.endswith("_out"):
            assert net.getEdge(chain[0]).getFromNode().getID() == node, name
    ego_in, ego_out = net.getEdge(roles["approach_in"][-1]), net.getEdge(roles["exit_out"][0])
    # a left turn: the exit's heading is the approach's turned by about +90 degrees (left positive)
    a = np.array(ego_in.getShape()[-1]) - np.array(ego_in.getShape()[-2])
    b = np.array(ego_out.getShape()[1]) - np.array(ego_out.getShape()[0])
    turn = np.degrees(np.arctan2(a[0] * b[1] - a[1] * b[0], a @ b))
    assert 45 < turn < 135


def first_spawned(backend, steps: int = 600, every_flow: bool = False):
    """The first flow vehicle that enters after the episode's start (past the prefill), at its
    first step; with `every_flow`, (id, edge, front position) of the first of each flow, each
    read at its own first step (a flow per lane: EnterActorFlow)."""
    from caad_sim.core.types import EgoState

    r = backend.route
    ego = EgoState(float(r.points[0][0]), float(r.points[0][1]), float(r.heading[0]), 0.0)
    seen = {v for v in backend.ls.vehicle.getIDList() if v.startswith("fl.")}
    flows = {v.split(".")[1] for v in seen}
    first: dict[str, str] = {}
    for _ in range(steps):
        backend.step(ego)
        for v in backend.ls.vehicle.getIDList():
            if v.startswith("fl.") and v not in seen and v.split(".")[1] not in first:
                first[v.split(".")[1]] = (v, backend.ls.vehicle.getRoadID(v), np.array(backend.ls.vehicle.getPosition(v))) \
                    if every_flow else v
        if first and (not every_flow or set(first) >= flows):
            return list(first.values()) if every_flow else next(iter(first.values()))
    return list(first.values()) if every_flow else None


@pytest.mark.slow
@pytest.mark.parametrize("route_id", ["26401", "27506"])
def test_a_flow_starts_at_its_source_position(route_id):
    """A flow from upstream's start_actor_flow (MergerIntoSlowTrafficV2 26401, EnterActorFlow 27506)
    enters there: the front of the first car the source lane's flow spawns is within 2 m of the
    source, and each other lane's flow (EnterActorFlow has one per lane) enters beside it."""
    from caad_sim.backends.registry import make_backend

    geo = towns.route_geometries()[route_id]
    scenario = build_scenario(on_carla(route_id))
    backend = make_backend("sumo")
    backend.reset(scenario, 1)
    src = towns.carla_to_sumo(towns.read_town(geo["town"]),
                              [float(geo["params"]["start_actor_flow"][k]) for k in ("x", "y")])[0]
    cars = first_spawned(backend, every_flow=True)
    assert cars, "no vehicle of the flow entered at its source in 60 s"
    assert all(edge == scenario.layout.meta["flow"]["edges"][0] for _, edge, _ in cars)
    d = sorted(float(np.hypot(*(front - src))) for _, _, front in cars)
    assert d[0] < 2.0 and d[-1] < 2.0 + 3.5 * (len(d) - 1), d
    backend.close()


@pytest.mark.slow
def test_a_flow_whose_source_lies_in_a_junction_enters_where_the_road_leaves_it():
    """Route 26394's start_actor_flow lies on a junction's internal lane, where SUMO inserts no
    vehicle: its cars enter at the start of the road that leaves the junction that way."""
    from caad_sim.backends.registry import make_backend

    scenario = build_scenario(on_carla("26394"))
    flow = scenario.layout.meta["flow"]
    assert flow["source_m"] == 0.0
    backend = make_backend("sumo")
    backend.reset(scenario, 1)
    vid = first_spawned(backend)
    assert vid is not None
    assert backend.ls.vehicle.getRoadID(vid) == flow["edges"][0] and backend.ls.vehicle.getLanePosition(vid) < 2.0
    backend.close()


@pytest.mark.slow
def test_a_route_in_a_town_without_a_public_map_is_refused_with_one_line(tmp_path):
    p = subprocess.run([sys.executable, "-m", "caad_sim.cli.main", "run", "--routes", "mini54", "--roads", "carla",
                        "--policy", "cruise", "--out", str(tmp_path / "r")], capture_output=True, text=True)
    assert p.returncode == 2
    line = one_error_line(p.stderr)
    assert "Town12" in line and "--roads carla" in line and "bench220-towns" in line
    assert not (tmp_path / "r").exists()


@pytest.mark.slow
def test_town_results_are_byte_identical_across_jobs_and_reruns(tmp_path):
    def run(out, jobs):
        subprocess.run([sys.executable, "-m", "caad_sim.cli.main", "run", "--routes", "bench220-towns", "--roads",
                        "carla", "--route-ids", "28035", "27506", "25857", "--policy", "idm", "--jobs", str(jobs),
                        "--out", str(out), "--quiet"], check=True, capture_output=True)
        return {p.parent.name.split("_rep0_")[0]: p.read_bytes() for p in out.glob("*/metric_info.json")}

    one, two, again = run(tmp_path / "a", 1), run(tmp_path / "b", 2), run(tmp_path / "c", 2)
    assert len(one) == 3 and one == two == again
    run_json = json.loads((tmp_path / "a" / "run.json").read_text())
    assert run_json["roads"] == "carla"
