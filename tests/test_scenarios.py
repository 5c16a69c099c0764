"""Scenario types in closed loop: the defining event really happens in the episode, measured on
the Scenes, and the expert passes the route."""

import json
from pathlib import Path

import numpy as np
import pytest

from caad_sim.backends.highway import HighwayBackend
from caad_sim.backends.sumo import SumoBackend
from caad_sim.core.observer import EpisodeObserver
from caad_sim.metrics.record import build_record, is_success
from caad_sim.policies.registry import make_policy
from caad_sim.runner.episode import run_episode
from caad_sim.scenario.builder import build_scenario
from caad_sim.scenario.spec import load_route_set, load_scenario
from caad_sim.vehicle.controller import DEFAULT_CONTROLLER

pytestmark = [pytest.mark.slow, pytest.mark.engine]  # tiers: docs/testing.md

MINI = {e.id: e for e in load_route_set("mini54").routes}
GEOMETRY = Path(__file__).resolve().parent / "reference" / "bench2drive220_geometry.json"
BENCH = {e.id: e for e in load_route_set("bench220").routes}
ENGINES = {"sumo": SumoBackend, "highway": HighwayBackend}
BOTH = pytest.mark.parametrize("engine", sorted(ENGINES))  # the types highway-env plays: the same test on both


class Recorder(EpisodeObserver):
    def on_reset(self, entry, map_data, route, scene):
        self.map, self.route, self.scenes = map_data, route, [scene]

    def on_step(self, scene, plan, events, completion, penalty):
        self.scenes.append(scene)


def play(route_id, policy="expert", engine="sumo", controller=DEFAULT_CONTROLLER):
    rec = Recorder()
    res = run_episode(MINI.get(route_id) or BENCH[route_id], make_policy(policy), ENGINES[engine](), observer=rec,
                      controller=controller)
    record = build_record(index=0, route_id=route_id, scenario_name="x", weather_id="0", save_name="x", town="x",
                          route_completion=res.route_completion, events=res.events, failure=res.failure,
                          route_length=res.route_length, duration_game=res.duration_game, duration_system=0.0)
    return rec, res, record


def route_coords(route, x, y):
    s, lat = route.polyline.project(np.stack([np.atleast_1d(x), np.atleast_1d(y)], -1))
    return s, lat


def scenario_agents(rec, select=lambda a: a.role == "scenario"):
    """(scene, agent index, route s, lateral offset) of every selected agent in every scene."""
    for sc in rec.scenes:
        a = sc.agents
        for k in np.flatnonzero(select(a)):
            s_k, lat = route_coords(rec.route, a.x[k], a.y[k])
            yield sc, k, float(s_k[0]), float(lat[0])


def assert_expert_passes(record):
    assert is_success(record), (record["status"], {k: v for k, v in record["infractions"].items() if v})


@BOTH
def test_hard_break_stops_every_background_vehicle_ahead_for_ten_seconds(engine):
    """Upstream's HardBreakRoute: at the trigger the background activity stops every vehicle
    ahead of the ego on its road (StopFrontVehicles), holds them 10 s and lets them go."""
    rec, _, record = play("3540", engine=engine)
    started = next(sc.scenario.started_at for sc in rec.scenes if sc.scenario.started_at is not None)
    at_trigger = next(sc for sc in rec.scenes if sc.time >= started)
    s_e = route_coords(rec.route, at_trigger.ego.x, at_trigger.ego.y)[0][0]
    ahead = [at_trigger.agents.ids[k] for sc, k, s_a, lat in scenario_agents(
        rec, select=lambda a: a.role == "background") if sc is at_trigger and s_a > s_e and abs(lat) < 1.0]
    assert len(ahead) >= 2  # the road is not empty: upstream keeps two ahead of the ego in its lane
    speed = {sc.time: dict(zip(sc.agents.ids.tolist(), sc.agents.speed.tolist())) for sc in rec.scenes}
    times = sorted(speed)
    held = [t for t in times if started + 4.0 <= t <= started + 9.5]
    assert held and all(speed[t].get(vid, 0.0) < 0.1 for t in held for vid in ahead)  # all stand, from 4 s on
    assert any(speed[t].get(vid, 0.0) > 1.0 for t in times if t > started + 10.0 for vid in ahead)  # and drive on
    assert_expert_passes(record)


@BOTH
@pytest.mark.parametrize("route_id", ["1773", "2534", "2509"])  # ParkedObstacle, Accident, ConstructionObstacle
def test_obstacle_blocks_the_ego_lane_and_is_passed(route_id, engine):
    rec, res, record = play(route_id, engine=engine)
    first = rec.scenes[0].agents
    blockers = np.flatnonzero(first.role == "parked")
    s_b, lat_b = route_coords(rec.route, first.x[blockers], first.y[blockers])
    assert np.any(np.abs(lat_b) < 1.0)  # standing in the ego's lane
    final_s, _ = route_coords(rec.route, rec.scenes[-1].ego.x, rec.scenes[-1].ego.y)
    assert final_s[0] > s_b.max()  # and the ego got past it
    assert_expert_passes(record)


def test_light_is_red_when_the_ego_reaches_the_stop_line():
    rec, _, record = play("2373")
    sl = next(sl for sl in rec.map.stop_lines if sl.lane_id in rec.route.lane_ids)
    s_line, _ = route_coords(rec.route, *sl.position)
    waiting = []
    for sc in rec.scenes:
        s_e, _ = route_coords(rec.route, sc.ego.x, sc.ego.y)
        if 0.0 < s_line[0] - (s_e[0] + 0.5 * sc.ego.length) < 6.0 and sc.ego.speed < 0.1:
            waiting.append(sc.signals[sl.id])
    assert waiting and "red" in waiting  # it stood at the line on red
    assert_expert_passes(record)


def test_stop_sign_means_a_full_stop_at_the_line():
    rec, _, record = play("2416")
    sl = next(sl for sl in rec.map.stop_lines if sl.lane_id in rec.route.lane_ids)
    assert sl.kind == "stop_sign"
    s_line, _ = route_coords(rec.route, *sl.position)
    stops = [sc for sc in rec.scenes if sc.ego.speed < 0.1
             and 0.0 < s_line[0] - (route_coords(rec.route, sc.ego.x, sc.ego.y)[0][0] + 0.5 * sc.ego.length) < 4.0]
    assert stops
    assert_expert_passes(record)


# one route of every type whose flow is upstream's ActorFlow or BicycleFlow, from mini54:
# NonSignalizedJunctionLeftTurn, CrossingBicycleFlow, EnterActorFlow, InterurbanActorFlow,
# InterurbanAdvancedActorFlow, NonSignalizedJunctionLeftTurnEnterFlow, NonSignalizedJunctionRightTurn,
# SignalizedJunctionLeftTurn, SignalizedJunctionLeftTurnEnterFlow, SignalizedJunctionRightTurn,
# MergerIntoSlowTraffic, MergerIntoSlowTrafficV2, HighwayExit
# The probe of the blind flows: cruise, blind at 8 m/s, through HiP-AD's controller, whose slow
# start puts it in the flows' path on time. Under the tracker cruise reaches 8 m/s sooner and
# slips between flow cars on some routes; what is tested is the flow, so the probe is pinned.
PROBE = {"policy": "cruise", "controller": "hipad"}
BLIND_FLOW_ROUTES = ["2084", "3086", "2201", "23901", "23695", "28087", "2115", "3936", "28099", "2050", "2273",
                     "23771", "23658"]
# where the expert takes a gap in the flow (docs/scenarios.md lists those it cannot)
GAP_ROUTES = ["3086", "23901", "23695", "28087", "2115", "28099", "2050", "3936"]


def flow_passes(rec, within=2.0):
    """(route s, time) of every step a flow vehicle's centre was within `within` m of the route."""
    out = []
    for sc in rec.scenes:
        k = np.flatnonzero(sc.agents.role == "flow")
        if len(k):
            s_k, lat = route_coords(rec.route, sc.agents.x[k], sc.agents.y[k])
            inside = (np.abs(lat) < within) & (s_k > 1.0) & (s_k < rec.route.s[-1] - 1.0)
            out += [(float(v), sc.time) for v in s_k[inside]]
    return out


def nearest_flow_in_time(rec):
    """Seconds between the ego's centre passing a point of its route and the nearest flow vehicle
    at that point: small means the ego went through a live flow, not an empty road."""
    s_ego = np.array([float(route_coords(rec.route, sc.ego.x, sc.ego.y)[0][0]) for sc in rec.scenes])
    t_ego = np.array([sc.time for sc in rec.scenes])
    reach = np.maximum.accumulate(s_ego)
    best = np.inf
    for s_c, t_c in flow_passes(rec):
        j = int(np.searchsorted(reach, s_c))
        if j < len(t_ego):
            best = min(best, abs(t_ego[j] - t_c))
    return best


def test_the_flows_keep_their_speed_through_the_egos_path_and_cruise_hits_them():
    """Upstream's ActorFlow: constant speed, no yielding, no car-following, until its first
    collision. On every route every flow vehicle drives at one speed until cruise hits one, and
    cruise hits one on all but three, where it hits a background car first: on 2084 and 23901 it
    then crosses the flow between two cars; on 28099 it runs its red and, turning wide, clips a
    car at the stop line of the road it turns onto."""
    missed = []
    for route_id in BLIND_FLOW_ROUTES:
        rec, res, _ = play(route_id, **PROBE)
        hits = [e for e in res.events if e.key == "collisions_vehicle" and e.other_id.startswith("fl.")]
        if not hits:
            missed.append(route_id)
        until = hits[0].step if hits else rec.scenes[-1].step + 1
        speeds: dict[str, list[float]] = {}
        for sc in rec.scenes:
            if sc.step >= until:
                break
            for k in np.flatnonzero(sc.agents.role == "flow"):
                speeds.setdefault(str(sc.agents.ids[k]), []).append(float(sc.agents.speed[k]))
        assert speeds, route_id
        for vid, v in speeds.items():
            assert max(v) - min(v) < 0.05, (route_id, vid, min(v), max(v))  # never slowed, not even for the ego
    assert set(missed) <= {"2084", "23901", "28099"}, missed


@pytest.mark.parametrize("route_id", GAP_ROUTES)
def test_the_expert_takes_a_gap_in_the_blind_flow(route_id):
    """The expert goes through the live flow (a flow vehicle at the same point of its route less
    than 4 s before or after it), without touching it."""
    rec, _, record = play(route_id)
    assert nearest_flow_in_time(rec) < 4.0
    assert_expert_passes(record)


@pytest.mark.parametrize("route_id", ["28087", "28099"])
def test_the_enter_flow_comes_from_the_opposite_approach_and_turns_right_into_the_egos_exit(route_id, capfd):
    """Upstream's JunctionLeftTurnEnterFlow: the flow's source is the opposite approach and its sink
    the exit a right turn gives (the ego's). Every flow car starts heading against the ego's start
    (or along its exit: the prefill runs from source to sink), and those that start on the
    opposite approach turn onto the ego's exit, showing their right blinker before the junction,
    which is what lets the expert (and a human) know they will not cross its path. The prefill
    leaves out the places SUMO would refuse on that minor approach (it prints an error for each)."""
    rec, _, _ = play(route_id)
    assert "will not be able to depart" not in capfd.readouterr().err
    d = np.diff(rec.route.points, axis=0)
    start, end = np.arctan2(d[0, 1], d[0, 0]), np.arctan2(d[-1, 1], d[-1, 0])
    first, last, blinked = {}, {}, set()
    for sc in rec.scenes:
        a = sc.agents
        for k in np.flatnonzero(a.role == "flow"):
            vid = str(a.ids[k])
            first.setdefault(vid, float(a.yaw[k]))
            last[vid] = float(a.yaw[k])
            if a.turn_signal[k] == -1:
                blinked.add(vid)
    opposite = {v for v, y in first.items() if np.cos(y - start) < -0.9}
    assert all(v in opposite or np.cos(y - end) > 0.9 for v, y in first.items())
    turned = {v for v in opposite if np.cos(last[v] - end) > 0.9}  # onto our exit
    assert len(turned) >= 2 and turned <= blinked


def test_the_interurban_flow_runs_the_egos_way_from_behind_as_in_the_route_xml():
    """InterurbanActorFlow 23901: in the route file the flow's source lies behind the ego's start
    and its sink ahead, so the flow travels the ego's way; here every flow car heads the ego's way
    where it drives, and the ego meets cars that come up from behind it."""
    geometry = {g["id"]: g for g in json.loads(GEOMETRY.read_text())}
    g = geometry["23901"]
    wps = np.asarray(g["wps"], dtype=float)
    heading = (wps[1] - wps[0]) / np.linalg.norm(wps[1] - wps[0])
    loc = lambda key: np.array([float(g["params"][key]["x"]), float(g["params"][key]["y"])])  # noqa: E731
    source, sink = loc("start_actor_flow"), loc("end_actor_flow")
    assert (source - wps[0]) @ heading < 0 < (sink - wps[0]) @ heading  # the route file's layout
    rec, _, _ = play("23901")
    behind, passed = set(), set()
    for sc in rec.scenes:
        a = sc.agents
        flow = np.flatnonzero(a.role == "flow")
        s_f, _ = route_coords(rec.route, a.x[flow], a.y[flow])
        i = np.clip(np.searchsorted(rec.route.s, s_f), 0, len(rec.route.s) - 1)
        assert (np.cos(a.yaw[flow] - rec.route.heading[i]) > 0.8).all()  # the ego's way
        s_e = route_coords(rec.route, sc.ego.x, sc.ego.y)[0][0]
        for k, s in zip(flow, s_f):
            if s < s_e - 5.0:
                behind.add(str(a.ids[k]))
            elif s > s_e + 5.0 and str(a.ids[k]) in behind:
                passed.add(str(a.ids[k]))
    assert passed  # cars that were behind the ego came by it


def test_the_whole_flow_wakes_when_one_of_it_hits_the_ego():
    """Upstream's collision sensor stops the constant velocity of every actor of the flow: after
    cruise is hit, flow vehicles slow for what is ahead of them again."""
    rec, res, _ = play("2115", **PROBE)
    hit = next(e for e in res.events if e.key == "collisions_vehicle" and e.other_id.startswith("fl."))
    after = {}
    for sc in rec.scenes:
        if sc.step > hit.step + 20:
            for k in np.flatnonzero((sc.agents.role == "flow") & (sc.agents.ids != hit.other_id)):
                after.setdefault(str(sc.agents.ids[k]), []).append(float(sc.agents.speed[k]))
    flow_speed = float(MINI["2115"].params["flow_speed"])
    assert any(min(v) < flow_speed - 1.0 for v in after.values())  # others than the one that hit us


def test_invading_vehicles_cut_into_the_ego_lane():
    rec, _, record = play("2790")
    intrusion = 0.0
    for sc, k, _, lat in scenario_agents(rec):
        # body edge relative to the ego lane's left boundary (half a lane, 1.75 m, from the route)
        intrusion = max(intrusion, 1.75 - (abs(lat) - 0.5 * sc.agents.width[k]))
    assert intrusion > 0.3
    assert_expert_passes(record)


@BOTH
def test_merge_into_a_slow_flow(engine):
    rec, _, record = play("2273", engine=engine)
    assert nearest_flow_in_time(rec) < 4.0  # it merged into the live flow
    assert_expert_passes(record)


def test_cruise_runs_the_red_light():
    _, _, record = play("2373", policy="cruise")
    assert record["infractions"]["red_light"]


def ego_trigger_step(rec):
    """The step the scenario triggered at, as the backend records it (ScenarioState.started_at):
    the ego's route progress reaching the route's trigger_at_m. A projection of the ego's position
    would put it a few steps later where the ego creeps up to the trigger at about 1 m/s."""
    started = next(sc.scenario.started_at for sc in rec.scenes if sc.scenario.started_at is not None)
    return next(sc.step for sc in rec.scenes if sc.time >= started - 1e-6)


# SignalizedJunctionLeftTurn, SignalizedJunctionRightTurn, SignalizedJunctionLeftTurnEnterFlow
@pytest.mark.parametrize("route_id", ["3936", "2050", "28099"])
def test_signalised_turn_holds_the_ego_red_then_gives_green_with_the_flow(route_id):
    """CARLA's freeze: from the trigger, the ego's light red for 5 s while the flow's is green,
    then both green; a blind cruise policy arrives inside those 5 s and runs the red."""
    entry = MINI[route_id]
    light = next(a for a in load_scenario(entry.scenario_type).actors if a.behaviour == "traffic_light")
    rec, _, record = play(route_id)
    ego_line = next(sl for sl in rec.map.stop_lines if sl.lane_id in rec.route.lane_ids)
    flow_lines = [sl for sl in rec.map.stop_lines if rec.map.lanes[sl.lane_id].road_id in light.green_with]
    t0 = ego_trigger_step(rec)
    by_step = {sc.step: sc for sc in rec.scenes}
    for step in range(t0 + 3, t0 + 47):  # the switch lands within two steps of the trigger
        assert by_step[step].signals[ego_line.id] == "red"
        assert all(by_step[step].signals[sl.id] == "green" for sl in flow_lines)
    assert by_step[t0 + 53].signals[ego_line.id] == "green"
    assert_expert_passes(record)
    _, _, blind = play(route_id, policy="cruise")
    assert blind["infractions"]["red_light"]


def test_the_bicycle_flow_ignores_the_lights_and_never_wakes():
    """CrossingBicycleFlow 3086 as upstream's cross_bicycle_flow.py: from the trigger every light is
    red for 5 s, then only the ego's turns green; the cyclists (BicycleFlow: BasicAgents that
    ignore lights and vehicles) ride through their red at one speed, and when blind cruise hits
    one, the others ride on as before: the flow never wakes."""
    rec, _, record = play("3086")
    ego_line = next(sl for sl in rec.map.stop_lines if sl.lane_id in rec.route.lane_ids)
    t0 = ego_trigger_step(rec)
    by_step = {sc.step: sc for sc in rec.scenes}
    for step in range(t0 + 3, t0 + 47):
        assert set(by_step[step].signals.values()) == {"red"}, step  # every light
    after = by_step[t0 + 53].signals
    ego_road = rec.map.lanes[ego_line.lane_id].road_id
    assert after[ego_line.id] == "green"
    assert all(after[sl.id] == "red" for sl in rec.map.stop_lines if rec.map.lanes[sl.lane_id].road_id != ego_road)
    assert_expert_passes(record)
    rec, res, _ = play("3086", **PROBE)
    hit = next(e for e in res.events if e.key == "collisions_vehicle" and e.other_id.startswith("fl."))
    flow_speed = float(MINI["3086"].params["flow_speed"])
    later = [float(sc.agents.speed[k]) for sc in rec.scenes if sc.step > hit.step + 10
             for k in np.flatnonzero((sc.agents.role == "flow") & (sc.agents.ids != hit.other_id))]
    assert later and min(later) > flow_speed - 0.05  # nobody slowed: not for the crash, not for a red


def test_each_approach_gets_its_own_green_and_the_cycle_start_follows_the_seed():
    """CARLA's light groups: one approach green at a time; the phase the route starts in is drawn
    from the seed."""
    entry = MINI["26458"]  # T_Junction: only the town's light, no scenario control
    starts = {}
    for seed in (1, 2, 3, 1):
        backend = SumoBackend()
        map_data, _, scene = backend.reset(build_scenario(entry), seed)
        tl = backend.ls.trafficlight
        (tls,) = tl.getIDList()
        edge_of = {lk.link_index: map_data.lanes[lk.from_lane].road_id for lk in map_data.links if lk.tls_id == tls}
        for phase in tl.getAllProgramLogics(tls)[0].phases:
            assert len({edge_of[j] for j, c in enumerate(phase.state) if c in "Gg" and j in edge_of}) <= 1
        starts.setdefault(seed, []).append((tl.getPhase(tls), round(tl.getNextSwitch(tls) - backend.ls.simulation.getTime(), 1)))
        backend.close()
    assert starts[1][0] == starts[1][1]  # same seed, same start
    assert len({starts[s][0] for s in (1, 2, 3)}) > 1


def lane_entries(rec, role="scenario"):
    """(step, gap m from the ego's front bumper to the agent's rear along the route, ego speed) at
    each step where a scenario vehicle's body is inside the ego's lane (1.75 m either side of the
    route) and ahead of the ego, having been outside it the step before."""
    out, inside_before = [], set()
    for sc in rec.scenes:
        a = sc.agents
        s_e, _ = route_coords(rec.route, sc.ego.x, sc.ego.y)
        inside_now = set()
        for k in np.flatnonzero(a.role == role):
            s_a, lat = route_coords(rec.route, a.x[k], a.y[k])
            if abs(lat[0]) - 0.5 * a.width[k] < 1.75 and s_a[0] > s_e[0]:
                inside_now.add(a.ids[k])
                if a.ids[k] not in inside_before and sc.step > 0:
                    out.append((sc.step, s_a[0] - 0.5 * a.length[k] - (s_e[0] + 0.5 * sc.ego.length), sc.ego.speed))
        inside_before = inside_now
    return out


@BOTH
@pytest.mark.parametrize("route_id", ["1711", "2709", "2286"])  # ParkingCutIn, StaticCutIn, HighwayCutIn
def test_cut_in_enters_the_ego_lane_close_ahead(route_id, engine):
    rec, _, record = play(route_id, engine=engine)
    entries = lane_entries(rec)
    assert entries, "no vehicle cut into the ego's lane"
    step, gap, speed = min(entries, key=lambda e: e[1])
    # close ahead of a moving ego: under 2 s of its speed (upstream starts the cut-ins on 2.35-2.7 s
    # of time to arrival, and the car takes 2.5-3 s to come across)
    assert gap / speed < 2.0 and speed > 4.0, (step, gap, speed)
    assert_expert_passes(record)


@BOTH
def test_the_highway_cut_in_comes_down_the_ramp_in_sync_with_the_ego_and_cuts_in_at_80_percent(engine):
    """HighwayCutIn 2286 as highway_cut_in.py: the car stands on the on-ramp until the trigger,
    then times its run to be 10 m past the merge when the ego reaches the merge
    (SyncArrivalWithAgent), cuts into the ego's lane at 80 % of the ego's speed then, and is gone
    after 0.3 + 2 + 3 s."""
    rec, _, record = play("2286", engine=engine)
    lanes = rec.map.lanes
    track = {sc.step: k for sc in rec.scenes for k in np.flatnonzero(sc.agents.ids.astype(str) == "sc.cut0")}
    by_step = {sc.step: sc for sc in rec.scenes}
    first = by_step[min(track)]
    assert first.agents.speed[track[first.step]] == 0.0  # standing on the ramp
    on_ramp = rec.map.nearest_lane((first.agents.x[track[first.step]], first.agents.y[track[first.step]]))[0]
    assert on_ramp.road_id == "ramp"
    # the Scene where the ego's route first runs on the merged-into edge: the car 10 m past the merge
    s_merge = float(rec.route.s[next(i for i, ln in enumerate(rec.route.lane_ids) if lanes[ln].road_id == "weave")])
    at = next(sc for sc in rec.scenes if route_coords(rec.route, sc.ego.x, sc.ego.y)[0][0] >= s_merge)
    k = track[at.step]
    along = float(lanes["weave_0"].polyline.project(np.array([at.agents.x[k], at.agents.y[k]]))[0])
    assert along == pytest.approx(10.0, abs=2.5), along
    # from then on it drives at one speed, 80 % of the ego's when it began the cut-in
    after = [(sc.step, float(sc.agents.speed[track[sc.step]])) for sc in rec.scenes
             if sc.step > at.step + 1 and sc.step in track]
    assert after and max(v for _, v in after) - min(v for _, v in after) < 0.05
    assert after[0][1] == pytest.approx(0.8 * by_step[at.step].ego.speed, abs=0.8)
    gone_after = (max(track) - at.step) * 0.1
    ended_first = max(track) == rec.scenes[-1].step  # the ego finished the route before it went
    assert gone_after == pytest.approx(5.3, abs=0.5) or (gone_after < 5.3 and ended_first)  # then gone
    assert_expert_passes(record)


@pytest.mark.parametrize(("route_id", "tta", "within"), [("1711", 2.35, 10.0), ("2709", 2.7, 15.0)])  # ParkingCutIn, StaticCutIn
def test_the_cut_in_starts_on_time_to_arrival(route_id, tta, within):
    """Upstream's InTimeToArrivalToLocation on the cut-in car's spot: it pulls out when the ego,
    at its present speed, is `tta` s from it, or `within` m, for a fast and a slow ego alike."""
    for policy in ("cruise", "expert"):
        rec, _, _ = play(route_id, policy=policy)
        rows = list(scenario_agents(rec, lambda a: np.char.startswith(a.ids.astype(str), "sc.cut")))
        lat0 = abs(rows[0][3])
        start = next(sc for sc, _, _, lat in rows if abs(lat) < lat0 - 0.05)  # the first Scene it has moved in
        before = rec.scenes[start.step - 1]
        gap = rows[0][2] - route_coords(rec.route, before.ego.x, before.ego.y)[0][0]
        assert gap / max(before.ego.speed, 1e-3) == pytest.approx(tta, abs=0.25) or gap <= within + 1.0, (policy, gap)


@pytest.mark.parametrize("route_id", ["1711", "18305"])  # ParkingCutIn, direction left and right
def test_the_parking_cut_in_waits_in_a_parking_lane_behind_a_parked_car(route_id):
    """Upstream: the car that cuts in is parked 35 m past the trigger, on the `direction` side, and a
    parked car 28 m past the trigger hides it; neither stands in a lane anyone drives in."""
    rec, _, _ = play(route_id, policy="cruise")
    first = rec.scenes[0].agents
    side = 1.0 if BENCH[route_id].params["direction"] == "left" else -1.0
    parked = {}
    for k in np.flatnonzero(first.role != "background"):
        lane, _, _ = rec.map.nearest_lane((first.x[k], first.y[k]))
        s_k, lat = route_coords(rec.route, first.x[k], first.y[k])
        parked[str(first.ids[k])] = (lane.kind, float(s_k[0]) - BENCH[route_id].trigger_at_m, float(lat[0]))
    cut = next(v for k, v in parked.items() if k.startswith("sc.cut"))
    blocker = [v for k, v in parked.items() if not k.startswith("sc.cut") and abs(v[1] - 28.0) < 1.5]
    assert cut[0] == "parking" and abs(cut[1] - 35.0) < 1.5 and np.sign(cut[2]) == side, cut
    assert blocker and blocker[0][0] == "parking" and np.sign(blocker[0][2]) == side, parked


@BOTH
def test_cruise_hits_the_parked_car_that_cuts_in(engine):
    _, _, record = play("1711", policy="cruise", engine=engine)
    assert record["infractions"]["collisions_vehicle"]


@BOTH
def test_cyclists_ride_in_the_ego_lane_and_are_passed(engine):
    rec, _, record = play("1790", engine=engine)
    bikes_in_lane = [sc.agents.speed[k] for sc, k, _, lat in
                     scenario_agents(rec, lambda a: (a.kind == "bicycle") & (a.role == "scenario"))
                     if abs(lat) < 1.75 and sc.agents.speed[k] > 0.5]
    assert bikes_in_lane and max(bikes_in_lane) < 4.0  # slow riders inside the ego's lane
    assert got_past_every(rec, lambda a: (a.kind == "bicycle") & (a.role == "scenario"))
    assert_expert_passes(record)


def got_past_every(rec, select) -> bool:
    """The ego's centre was ahead (along its route) of every selected agent in some Scene that shows them."""
    for sc in rec.scenes:
        k = np.flatnonzero(select(sc.agents))
        if len(k) and route_coords(rec.route, sc.ego.x, sc.ego.y)[0][0] > \
                route_coords(rec.route, sc.agents.x[k], sc.agents.y[k])[0].max():
            return True
    return False


@BOTH
def test_sequential_lane_changes_end_two_lanes_over(engine):
    rec, _, record = play("17563", engine=engine)
    lanes = [rec.map.lanes[lid] for lid in dict.fromkeys(rec.route.lane_ids) if not rec.map.lanes[lid].in_junction]
    changes = sum(1 for a, b in zip(lanes, lanes[1:]) if a.road_id == b.road_id and a.index != b.index)
    assert changes >= 2
    ego = rec.scenes[-1].ego
    end_lane = rec.map.nearest_lane((ego.x, ego.y))[0]
    assert end_lane.index != rec.map.lanes[rec.route.lane_ids[0]].index
    assert_expert_passes(record)


@BOTH
def test_control_loss_shakes_the_controls_on_three_debris_patches(engine):
    """Upstream's ControlLoss: noise on the ego's controls while it is within 2 m of debris 14,
    48 and 74 m past the trigger, drawn anew every step around a mean with a sign of its own."""
    rec, _, record = play("3561", engine=engine)
    runs, last = [], None
    for sc in rec.scenes:
        if sc.scenario.control_noise != (0.0, 0.0):
            if last is None or sc.step != last + 1:
                runs.append([])
            runs[-1].append((route_coords(rec.route, sc.ego.x, sc.ego.y)[0][0], *sc.scenario.control_noise))
            last = sc.step
    assert len(runs) == 3
    trigger = MINI["3561"].trigger_at_m
    for run, at in zip(runs, (14.0, 48.0, 74.0)):
        s, accel, steer = (np.array(c) for c in zip(*run))
        assert abs(np.median(s) - (trigger + at)) < 2.5 and np.ptp(s) <= 4.5  # within 2 m of the patch
        assert len(set(steer.tolist())) == len(steer)  # a new draw every step...
        assert abs(abs(steer.mean()) - 0.0385) < 0.015 and (np.sign(steer) == np.sign(steer.mean())).mean() > 0.9
    assert_expert_passes(record)


def test_highway_exit_crosses_the_fast_flow():
    """SUMO only: on highway-env the expert, starting from standstill beside the blind flow, finds
    no gap before the route's lane change and waits (docs/scenarios.md)."""
    rec, _, record = play("23658")
    assert nearest_flow_in_time(rec) < 4.0  # it crossed the live flow
    exit_lanes = {lid for lid in rec.route.lane_ids if rec.map.lanes[lid].road_id.startswith("exit")}
    assert exit_lanes  # the route leaves the motorway
    assert_expert_passes(record)


@BOTH
def test_merge_into_slow_traffic_v2(engine):
    rec, _, record = play("23771", engine=engine)
    assert nearest_flow_in_time(rec) < 4.0  # it merged into the live flow
    assert_expert_passes(record)


def ego_lateral(rec):
    """(step, lateral offset of the ego from the route, left positive) for every scene."""
    return [(sc.step, float(route_coords(rec.route, sc.ego.x, sc.ego.y)[1][0])) for sc in rec.scenes]


@pytest.mark.parametrize("route_id", ["1852", "1825", "3436", "2664"])
def test_two_ways_pass_through_the_oncoming_lane_between_oncoming_cars(route_id):
    # AccidentTwoWays, ConstructionObstacleTwoWays, HazardAtSideLaneTwoWays, ParkedObstacleTwoWays
    rec, _, record = play(route_id)
    lane_w = 3.5
    if route_id == "3436":  # cyclists at the lane edge: the ego gets past them, in or out of its lane
        assert got_past_every(rec, lambda a: (a.kind == "bicycle") & (a.role == "scenario"))
    else:  # the ego's centre crossed into the oncoming lane
        assert max(lat for _, lat in ego_lateral(rec)) > 0.5 * lane_w
    # the scenario's flow or, on HazardAtSideLaneTwoWays, the background activity's opposite traffic
    moving = lambda a: np.isin(a.role, ["scenario", "background"]) & (a.speed > 3.0)  # noqa: E731
    oncoming = sum(1 for sc, k, _, lat in scenario_agents(rec, moving)
                   if 0.5 * lane_w < lat < 1.5 * lane_w and np.cos(sc.agents.yaw[k] - sc.ego.yaw) < -0.8
                   and np.hypot(sc.agents.x[k] - sc.ego.x, sc.agents.y[k] - sc.ego.y) < 40.0)
    assert oncoming > 10  # oncoming vehicles came by while the ego was there
    assert_expert_passes(record)


def test_a_door_opens_into_the_ego_lane_and_the_ego_passes_it_between_oncoming_cars():
    """Upstream's car stands in the side lane and only its door swings into the ego's lane: the car
    stays out of the lane, the door does not, the ego's body goes round it into the oncoming lane's
    side, and `cruise`, which keeps its lane, hits the door."""
    rec, _, record = play("3464")
    doors = [sc.agents.select(sc.agents.door_open) for sc in rec.scenes if np.any(sc.agents.door_open)]
    assert doors
    d = doors[0]
    _, lat = route_coords(rec.route, d.x, d.y)
    reach = float(np.min(np.abs(lat)) - 0.5 * float(d.width[0]))  # the door's edge, from the route's centre
    assert reach < 1.75 - 0.5  # the door reaches well into the ego's lane...
    car = next((sc.agents.x[k], sc.agents.y[k], sc.agents.width[k]) for sc in rec.scenes[:1]
               for k in np.flatnonzero(sc.agents.role == "parked"))
    assert abs(route_coords(rec.route, car[0], car[1])[1][0]) - 0.5 * car[2] > 1.75  # ...the car stands outside it
    shift = max(lat for _, lat in ego_lateral(rec))
    assert shift - 0.5 * rec.scenes[0].ego.width > -reach  # the ego's right side cleared the door's edge
    assert_expert_passes(record)
    _, _, blind = play("3464", policy="cruise")
    assert blind["infractions"]["collisions_layout"]


def opposite_flow_start(rec):
    """(time the opposite flow started, as the script says, the time and route s where its first
    car appeared and the top speed its cars reached, and the background opposite vehicles seen
    before and after the start)."""
    t_start = next(sc.time for sc in rec.scenes if any("opposite flow starts" in m for m in sc.scenario_events))
    first, top = None, 0.0
    before, after = set(), set()
    for sc in rec.scenes:
        a = sc.agents
        ids = a.ids.astype(str)
        k = np.flatnonzero(np.char.startswith(ids, "sc.flow"))
        if first is None and len(k):  # measured along the route, straight on past its end
            s_k = rec.route.polyline.project(np.array([[a.x[k[0]], a.y[k[0]]]]), extend=True)[0][0]
            first = (sc.time, float(s_k), ids[k[0]])
        top = max([top, *a.speed[np.char.startswith(ids, "sc.flow")].tolist()])
        bg = np.flatnonzero((a.role == "background") & (np.cos(a.yaw - sc.ego.yaw) < -0.8))  # heading at us
        (before if sc.time < t_start else after).update(ids[bg])
    return t_start, (*first[:2], top), before, after


@pytest.mark.parametrize("route_id", ["1852", "2664", "1825"])  # AccidentTwoWays, ParkedObstacleTwoWays, Construction...
def test_the_opposite_flow_starts_5_s_after_the_ego_is_within_50_m_and_replaces_the_opposite_traffic(route_id):
    """Upstream's TwoWays obstacles: until the ego is within 50 m of the obstacle the opposite lane
    has the background activity's traffic; 5 s later that traffic stops coming and
    OppositeActorFlow starts, 1.5 m per km/h of the speed limit plus 30 m beyond the obstacle,
    at the limit (50 km/h here: 105 m, 13.9 m/s)."""
    entry = MINI[route_id]
    rec, _, _ = play(route_id)
    s_obstacle = entry.trigger_at_m + float(entry.params["distance"])
    t_near = next(sc.time for sc in rec.scenes if route_coords(rec.route, sc.ego.x, sc.ego.y)[0][0] >= s_obstacle - 50.0)
    t_start, (t_first, s_first, top), before, after = opposite_flow_start(rec)
    assert t_start - t_near == pytest.approx(5.0, abs=0.3)  # (the script's progress runs a step or two ahead)
    assert t_first - t_start < 0.5  # its first car enters at once, standing...
    assert s_first - s_obstacle == pytest.approx(1.5 * 13.9 * 3.6 + 30.0, abs=4.0)  # ...105 m beyond the obstacle
    assert top == pytest.approx(13.9, abs=0.5)  # and they drive at the limit
    assert before  # oncoming background traffic before the flow...
    assert not (after - before)  # ...and no new one after it


def test_the_door_opens_on_time_to_arrival_and_the_oncoming_flow_starts_5_s_later():
    """VehicleOpensDoorTwoWays 3464 as vehicle_opens_door.py: the door opens when the ego, at its
    present speed, would reach it within 3 s or is within 10 m; OppositeActorFlow starts 5 s later."""
    rec, _, _ = play("3464")
    opened = next(i for i, sc in enumerate(rec.scenes) if np.any(sc.agents.door_open))
    at = rec.scenes[opened - 1]  # the Scene of the step it opened in
    door = rec.scenes[opened].agents.select(rec.scenes[opened].agents.door_open)
    gap = float(route_coords(rec.route, door.x, door.y)[0][0] - route_coords(rec.route, at.ego.x, at.ego.y)[0][0])
    assert gap <= max(3.0 * at.ego.speed, 10.0) + 1.0 and gap > 3.0 * at.ego.speed - 2.5, (gap, at.ego.speed)
    t_start, _, _, _ = opposite_flow_start(rec)
    assert t_start - at.time == pytest.approx(5.0, abs=0.15)


def test_oncoming_drivers_brake_for_the_ego_in_their_lane():
    """TwoWays flows react to a car in their lane, as CARLA's traffic manager does: while the ego
    passes the obstacle, some oncoming car slows down for it, and none touches it."""
    rec, _, record = play("1852")  # AccidentTwoWays: the ego's centre goes into the oncoming lane
    slowed = set()
    for sc, k, _, lat in scenario_agents(rec, lambda a: (a.role == "scenario") & (a.kind == "car")):
        if 0.5 * 3.5 < lat < 1.5 * 3.5 and sc.agents.speed[k] < 5.0:  # the flow runs at 10 m/s
            slowed.add(sc.agents.ids[k])
    assert slowed
    assert not record["infractions"]["collisions_vehicle"]


@pytest.mark.parametrize("route_id", ["17752", "3248", "14194", "2144", "2164"])
def test_crossing_path_crosses_the_ego_path_ahead(route_id):
    # DynamicObjectCrossing, ParkingCrossingPedestrian, PedestrianCrossing, VehicleTurningRoute(+Pedestrian)
    rec, _, record = play(route_id)
    walkers = lambda a: (a.role == "scenario") & np.isin(a.kind, ["pedestrian", "bicycle"]) & (a.speed > 0.3)  # noqa: E731
    # on the ego's path, ahead of it, while it drives there
    crossed = [s_k for sc, k, s_k, lat in scenario_agents(rec, walkers)
               if abs(lat) < 1.0 and 0.0 < s_k - route_coords(rec.route, sc.ego.x, sc.ego.y)[0][0] < 60.0]
    assert crossed
    if route_id == "14194":  # PedestrianCrossing: on the crosswalk at the junction's entry, as upstream
        entry = float(rec.route.s[np.flatnonzero(rec.route.in_junction)[0]])
        assert entry - 6.0 < np.median(crossed) < entry, (np.median(crossed), entry)
    assert_expert_passes(record)


RUNNER_ROUTES = ["2082", "2127", "2844", "26944"]  # RunningRedLight opposite/left/right, TakingPriority right


def runner_track(rec):
    """(step, x, y, speed) of the priority runner in each Scene where it exists."""
    out = []
    for sc in rec.scenes:
        k = np.flatnonzero(np.char.startswith(sc.agents.ids.astype(str), "sc.run"))
        if len(k):
            out.append((sc.step, sc.agents.x[k[0]], sc.agents.y[k[0]], sc.agents.speed[k[0]]))
    return np.array(out)


@pytest.mark.parametrize("route_id", RUNNER_ROUTES)
def test_the_priority_runner_goes_straight_across_the_egos_path_and_cruise_hits_it(route_id):
    """Upstream's runner enters from the approach `direction` names and goes straight across, at
    60 km/h: its path crosses the ego's route inside the junction, and a blind driver meets it."""
    from shapely.geometry import LineString, Point

    rec, res, _ = play(route_id, policy="cruise")
    track = runner_track(rec)
    assert len(track) > 10
    step = np.hypot(np.diff(track[:, 1]), np.diff(track[:, 2]))
    heading = np.unwrap(np.arctan2(np.diff(track[:, 2]), np.diff(track[:, 1]))[step > 0.1])
    assert np.ptp(heading) < np.radians(10)  # straight across, no turn
    assert np.max(track[:, 3]) == pytest.approx(16.7, abs=0.1)
    route = LineString(rec.route.points)
    on_route = [Point(x, y) for _, x, y, _ in track if route.distance(Point(x, y)) < 1.0]
    assert on_route and rec.map.junctions["C"].buffer(1.0).contains(on_route[0])  # where the paths meet
    hits = [e for e in res.events if e.key == "collisions_vehicle" and e.other_id.startswith("sc.run")]
    assert hits, [e.message for e in res.events]


@pytest.mark.parametrize("route_id", ["2127", "2844"])  # TakingPriority from the right, RunningRedLight from the right
def test_the_runner_stands_in_sight_from_the_trigger_and_starts_on_time_to_arrival(route_id):
    """Upstream's OppositeVehicleJunction: at the trigger the emergency vehicle stands 30 m before
    the junction on its approach, where a sensor sees it; it starts at 60 km/h when the ego is 2.2 s
    (or 12 m) from where their paths cross, so it reaches the ego's path about 2 s later."""
    from shapely.geometry import LineString, Point

    rec, _, _ = play(route_id, policy="cruise")
    t0 = next(sc.scenario.started_at for sc in rec.scenes if sc.scenario.started_at is not None)
    rows = [(sc.time, sc.agents.x[k], sc.agents.y[k], sc.agents.speed[k]) for sc in rec.scenes
            for k in np.flatnonzero(np.char.startswith(sc.agents.ids.astype(str), "sc.run"))]
    assert rows[0][0] - t0 < 0.25 and rows[0][3] == 0.0  # there, standing, from the trigger
    junction = rec.map.junctions["C"]
    assert 28.0 < junction.distance(Point(rows[0][1], rows[0][2])) < 36.0
    start = next(t for t, _, _, v in rows if v > 0.0)
    assert start - rows[0][0] > 0.5  # it stood in sight
    route = LineString(rec.route.points)
    reach = next(t for t, x, y, _ in rows if route.distance(Point(x, y)) < 1.0)
    assert 1.5 < reach - start < 3.0, (start, reach)


@pytest.mark.parametrize("route_id", ["2082", "2127"])
def test_the_expert_brakes_for_the_priority_runner(route_id):
    rec, _, record = play(route_id)
    assert len(runner_track(rec)) > 10
    if route_id == "2082":  # the ego had green: the runner ran a red light
        sl = next(sl for sl in rec.map.stop_lines if sl.lane_id in rec.route.lane_ids)
        assert "green" in {sc.signals[sl.id] for sc in rec.scenes}
    assert_expert_passes(record)


@pytest.mark.parametrize("route_id", ["2204", "27494", "27532"])
def test_the_blocker_waits_for_the_ego_and_leaves_10_s_after_it_came_within_13_m(route_id):
    """Upstream's BlockedIntersection: the blocker is still there when the ego reaches it (within
    13 m), stands 10 s more, then drives off; the expert waits behind it and passes."""
    rec, _, record = play(route_id)
    xy0 = near = moved = None
    for sc in rec.scenes:
        k = np.flatnonzero(np.char.startswith(sc.agents.ids.astype(str), "pk."))
        if not len(k):
            continue
        bx, by = sc.agents.x[k[0]], sc.agents.y[k[0]]
        xy0 = (bx, by) if xy0 is None else xy0
        if near is None and np.hypot(sc.ego.x - bx, sc.ego.y - by) < 13.0:
            near = sc.time
        if moved is None and np.hypot(bx - xy0[0], by - xy0[1]) > 0.5:
            moved = sc.time
    assert near is not None and moved is not None  # the ego met it, and it left
    assert 10.0 <= moved - near <= 13.0  # released 10 s after; a second or two to roll half a metre
    assert_expert_passes(record)


@pytest.mark.parametrize("route_id", ["26458", "2390", "14842"])  # T_Junction, VanillaNonSignalizedTurn, ...GreenLight
def test_the_route_turns_through_a_junction(route_id):
    rec, _, record = play(route_id)
    assert rec.route.first_junction_index is not None
    turn = np.degrees(np.unwrap(rec.route.heading)[-1] - np.unwrap(rec.route.heading)[0])
    entry = MINI[route_id]
    assert np.sign(turn) == np.sign(entry.turn_deg) and abs(turn) > 30.0  # the way Bench2Drive's route turns
    if route_id == "14842":  # green for the ego when it crossed the line
        sl = next(sl for sl in rec.map.stop_lines if sl.lane_id in rec.route.lane_ids)
        s_line, _ = route_coords(rec.route, *sl.position)
        at_line = [sc.signals[sl.id] for sc in rec.scenes
                   if abs(route_coords(rec.route, sc.ego.x, sc.ego.y)[0][0] + 0.5 * sc.ego.length - s_line[0]) < 1.0]
        assert at_line and set(at_line) == {"green"}
    assert_expert_passes(record)


def test_emergency_vehicle_comes_close_behind_and_passes():
    rec, res, record = play("3364")
    behind = []  # (gap behind the ego, EV speed - ego speed) while it is behind
    passed = False
    for sc in rec.scenes:
        a = sc.agents
        for k in np.flatnonzero(a.emergency_lights):
            s_a = route_coords(rec.route, a.x[k], a.y[k])[0][0]
            s_e = route_coords(rec.route, sc.ego.x, sc.ego.y)[0][0]
            if s_a < s_e:
                behind.append((s_e - s_a, float(a.speed[k]) - sc.ego.speed))
            elif behind:
                passed = True  # it was behind, and is now ahead: it overtook the ego
    gaps = np.array(behind)
    assert len(gaps) and gaps[:, 0].min() < 0.5 * gaps[0, 0]  # it closed in on the ego...
    assert gaps[:, 1].max() > 2.0  # ...driving faster than it
    assert passed
    assert_expert_passes(record)


def test_parking_exit_starts_between_two_parked_cars():
    rec, _, record = play("1956")
    first = rec.scenes[0]
    start_lane = rec.map.lanes[rec.route.lane_ids[0]]
    assert start_lane.kind == "parking"
    parked = first.agents.select(first.agents.role == "parked")
    ego = first.ego
    ahead = (parked.x - ego.x) * np.cos(ego.yaw) + (parked.y - ego.y) * np.sin(ego.yaw)
    beside = -(parked.x - ego.x) * np.sin(ego.yaw) + (parked.y - ego.y) * np.cos(ego.yaw)
    in_row = np.abs(beside) < 1.0  # the same parking lane
    gap = float(BENCH["1956"].params["front_vehicle_distance"])  # upstream: centre to centre, about 4.3 m of kerb
    assert np.any(in_row & (np.abs(ahead - gap) < 0.5)) and np.any(in_row & (np.abs(ahead + gap) < 0.5)), ahead
    # upstream's side actor: on the driving lane beside the ego, driving off on autopilot, gone 50 m on
    ids = first.agents.ids.astype(str)
    k = int(np.flatnonzero(np.char.startswith(ids, "sc.off"))[0])
    a = first.agents
    ahead_k = (a.x[k] - ego.x) * np.cos(ego.yaw) + (a.y[k] - ego.y) * np.sin(ego.yaw)
    _, dist_k, _ = rec.map.nearest_lane((a.x[k], a.y[k]), kinds=("driving",))
    assert abs(ahead_k) < 1.0 and dist_k < 0.5
    track = [(sc.time, sc.agents.x[j], sc.agents.y[j]) for sc in rec.scenes
             for j in np.flatnonzero(sc.agents.ids.astype(str) == ids[k])]
    assert np.hypot(track[-1][1] - a.x[k], track[-1][2] - a.y[k]) > 40.0  # it drove off...
    assert track[-1][0] < rec.scenes[-1].time  # ...and went
    end = rec.scenes[-1].ego
    assert rec.map.nearest_lane((end.x, end.y), kinds=("driving",))[1] < 1.0  # out on the driving lane
    assert_expert_passes(record)


def test_a_green_with_edge_not_on_the_road_is_a_clear_setup_error():
    from dataclasses import replace

    from caad_sim.core.engine import EngineError
    from caad_sim.scenario.builder import Scenario

    built = build_scenario(MINI["3936"])
    actors = tuple(a.model_copy(update={"green_with": ["X_in"]}) if a.behaviour == "traffic_light" else a
                   for a in built.spec.actors)
    spec = replace(built.spec, actors=actors)
    backend = SumoBackend()
    try:
        with pytest.raises(EngineError, match=r"green_with: expected edges of this road \(E_in, .*got \['X_in'\]"):
            backend.reset(Scenario(built.entry, spec, built.layout), 1)
    finally:
        backend.close()


# DynamicObjectCrossing, ParkingCrossingPedestrian, VehicleTurningRoute, VehicleTurningRoutePedestrian
@pytest.mark.parametrize(("route_id", "tta", "kind"), [("17752", 2.1, "pedestrian"), ("3248", 2.15, "pedestrian"),
                                                 ("2144", 1.8, "bicycle"), ("2164", 2.2, "pedestrian")])
def test_the_walker_starts_on_time_to_arrival_whatever_the_egos_speed(route_id, tta, kind):
    """Upstream's InTimeToArrivalToLocation: the walker (or cyclist) starts when the ego, at its
    present speed, is `tta` s from the crossing point (or 6 m), so a slower ego meets it nearer."""
    angle = float(BENCH[route_id].params.get("crossing_angle", 0) or 0)
    tta += 0.1 * np.floor(angle / 5.0)
    walker = lambda a: (a.role == "scenario") & (a.kind == kind)  # noqa: E731
    gaps = {}
    for policy in ("cruise", "expert"):
        rec, res, record = play(route_id, policy=policy)
        rows = list(scenario_agents(rec, walker))
        s_cross = min(rows, key=lambda r: abs(r[3]))[2]
        moving = next(sc.step for sc, k, _, _ in rows if sc.agents.speed[k] > 0)
        start = rec.scenes[moving - 1]  # the Scene of the step it started in (it shows moving from the next)
        s_ego = route_coords(rec.route, start.ego.x, start.ego.y)[0][0]
        gap = s_cross - s_ego
        assert gap / max(start.ego.speed, 1e-3) == pytest.approx(tta, abs=0.25) or gap <= 6.5, (policy, gap)
        gaps[policy] = (gap, start.ego.speed)
        if policy == "cruise" and route_id in ("17752", "3248"):  # on a straight road blind cruise hits it
            assert any(e.key == "collisions_pedestrian" for e in res.events)
        elif policy == "expert":
            assert_expert_passes(record)
    assert gaps["cruise"][1] != pytest.approx(gaps["expert"][1], abs=0.5)  # two speeds...
    assert gaps["cruise"][0] / gaps["cruise"][1] == pytest.approx(gaps["expert"][0] / gaps["expert"][1], abs=0.3)  # ...one time


def test_the_pedestrian_group_starts_on_time_to_arrival_each_walker_at_its_own_pace():
    """PedestrianCrossing 14194 as pedestrian_crossing.py: the group is released when the ego, at
    its present speed, would reach the crosswalk within 3.5 s or is within 12 m; each walker then
    waits its own 0-1.5 s and walks at its own 1.3-2.0 m/s."""
    rec, res, record = play("14194")
    k, said = next((k, m) for k, sc in enumerate(rec.scenes) for m in sc.scenario_events if "starts crossing" in m)
    at, start = rec.scenes[k - 1], rec.scenes[k]  # the ego as the step that released them saw it
    gap = float(said.split(" crossing ")[1].split(" m ")[0])
    assert gap <= max(3.5 * at.ego.speed, 12.0) + 1.0 and gap > 3.5 * at.ego.speed - 2.5, (gap, at.ego.speed)
    moved, speed = {}, {}
    for sc in rec.scenes:
        for k in np.flatnonzero((sc.agents.role == "scenario") & (sc.agents.kind == "pedestrian")):
            vid = str(sc.agents.ids[k])
            if sc.agents.speed[k] > 0:
                moved.setdefault(vid, sc.time)
                speed[vid] = float(sc.agents.speed[k])
    assert len(speed) == 3 and all(1.3 <= v <= 2.0 for v in speed.values()) and len(set(speed.values())) == 3
    assert all(start.time <= t <= start.time + 1.5 + 0.2 for t in moved.values()) and len(set(moved.values())) > 1
    assert_expert_passes(record)


def test_the_advanced_interurban_ego_comes_off_a_ramp_across_flow_1_into_the_lane_beyond_as_in_the_route_xml():
    """InterurbanAdvancedActorFlow 23695: in the route file the ego starts about 20 m right of
    flow 1's line, meets it at the route's turn and ends 3.5 m to its left with its heading. Here
    the ego starts on an on-ramp well right of flow 1's lane, crosses it and ends one lane to its
    left, parallel to it, between flows both running its way; blind cruise hits them."""
    geometry = {g["id"]: g for g in json.loads(GEOMETRY.read_text())}
    g = geometry["23695"]
    flip = np.array([1.0, -1.0])  # CARLA's left-handed frame to a right-handed one
    wps = np.asarray(g["wps"], dtype=float) * flip
    loc = lambda key: np.array([float(g["params"][key]["x"]), float(g["params"][key]["y"])]) * flip  # noqa: E731
    source, sink = loc("start_actor_flow"), loc("end_actor_flow")
    f = (sink - source) / np.linalg.norm(sink - source)
    left = np.array([-f[1], f[0]])
    assert (wps[0] - source) @ left < -15.0 and 2.5 < (wps[-1] - source) @ left < 4.5  # the route file's layout
    assert (wps[-1] - wps[-2]) @ f / np.linalg.norm(wps[-1] - wps[-2]) > 0.99
    rec, _, record = play("23695")
    end = rec.route.points[-1]
    h = rec.route.heading[-1]
    fwd, lft = np.array([np.cos(h), np.sin(h)]), np.array([-np.sin(h), np.cos(h)])
    flow1 = [float((np.array([sc.agents.x[k], sc.agents.y[k]]) - end) @ lft) for sc in rec.scenes
             for k in np.flatnonzero(np.char.startswith(sc.agents.ids.astype(str), "fl.flow0."))
             if float((np.array([sc.agents.x[k], sc.agents.y[k]]) - end) @ fwd) > -60.0]
    line = float(np.median(flow1))  # flow 1's lane, in the frame of the route's end
    assert 2.5 < -line < 4.5  # the ego ends one lane left of it
    assert float((rec.route.points[0] - end) @ lft) - line < -15.0  # and started well right of it
    assert np.cos(rec.route.heading[-1] - rec.route.heading[0]) < np.cos(np.deg2rad(15.0))  # off a ramp at an angle
    assert_expert_passes(record)
