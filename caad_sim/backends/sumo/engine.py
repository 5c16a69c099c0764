"""SumoBackend: one libsumo simulation per process."""

from __future__ import annotations

import contextlib
import functools
import math
import shutil
import tempfile
from pathlib import Path

import numpy as np

from caad_sim import EGO_LENGTH, EGO_WIDTH, STEP_S
from caad_sim.actors import BEHAVIOURS, BLIND_PREFIX, SumoContext, sumo_pose
from caad_sim.backends.sumo.background import BackgroundActivity, activity_topology
from caad_sim.backends.sumo.mapdata import build_map, build_route
from caad_sim.backends.sumo.netgen import build_network
from caad_sim.core.engine import EngineError
from caad_sim.core.progress import RouteTracker
from caad_sim.core.types import Agents, EgoState, ScenarioState, Scene, row_value
from caad_sim.scenario.builder import Scenario
from caad_sim.scenario.models import DEFAULT_VEHICLES_PER_HOUR
from caad_sim.scenario.netcache import NETS_KEPT, read_net

WARMUP_S = 40.0
TOWN_MATCH_M = 15.0  # m: on a CARLA town, the radius SUMO maps a placed vehicle in (SumoContext.match_m)
SUMO_OPTIONS = [
    "--step-length", str(STEP_S), "--no-step-log", "true", "--time-to-teleport", "-1",
    "--collision.action", "warn", "--collision.mingap-factor", "0", "--collision.check-junctions", "true",
    "--lanechange.duration", "2", "--no-warnings", "true", "--default.speeddev", "0.1",
    "--lanechange.overtake-right", "true",  # CARLA traffic has no keep-right rule; an emergency vehicle must pass either side
]
KIND_OF_CLASS = {"passenger": "car", "truck": "truck", "trailer": "truck", "bus": "bus", "coach": "bus",
                 "bicycle": "bicycle", "emergency": "emergency", "delivery": "car", "motorcycle": "car"}
BLUE_LIGHT_BIT = 1 << 11
BLINKER_RIGHT_BIT, BLINKER_LEFT_BIT = 1 << 0, 1 << 1  # TraCI VEH_SIGNAL_BLINKER_RIGHT, _LEFT

ROLE_OF_PREFIX = {"bg.": "background", "pk.": "parked", "st.": "parked", BLIND_PREFIX: "flow"}
VTYPES = """
  <vType id="ego" vClass="passenger" length="{length}" width="{width}" accel="3.0" decel="8.0" emergencyDecel="9.0" minGap="0.5" maxSpeed="40"/>
  <vType id="bg_car" vClass="passenger" length="4.6" width="1.85" accel="2.6" decel="4.5" emergencyDecel="9.0" sigma="0.5"/>
  <vType id="bg_truck" vClass="truck" length="8.0" width="2.4" accel="1.3" decel="4.0" emergencyDecel="8.0" sigma="0.5"/>
  <vTypeDistribution id="bg" vTypes="bg_car bg_truck" probabilities="0.9 0.1"/>
  <vType id="ba_car" vClass="passenger" length="4.6" width="1.85" accel="2.6" decel="4.5" emergencyDecel="9.0" sigma="0.5" impatience="1.0"/>
  <vType id="ba_truck" vClass="truck" length="8.0" width="2.4" accel="1.3" decel="4.0" emergencyDecel="8.0" sigma="0.5" impatience="1.0"/>
  <vTypeDistribution id="ba" vTypes="ba_car ba_truck" probabilities="0.9 0.1"/>
  <vType id="sc_car" vClass="passenger" length="4.6" width="1.85" accel="2.6" decel="4.5" emergencyDecel="9.0" sigma="0"/>
  <vType id="sc_agent" vClass="passenger" length="4.6" width="1.85" accel="2.6" decel="4.5" emergencyDecel="9.0" sigma="0" speedDev="0"/>
  <vType id="parked_car" vClass="custom1" length="4.6" width="1.85" sigma="0"/>
  <vType id="parked_truck" vClass="custom1" length="7.5" width="2.4" sigma="0"/>
  <vType id="police" vClass="custom1" length="4.9" width="1.9" sigma="0"/>
  <vType id="cone" vClass="custom1" length="0.4" width="0.4" minGap="0.3" sigma="0"/>
  <vType id="sign" vClass="custom1" length="0.6" width="1.6" minGap="0.3" sigma="0"/>
  <vType id="barrier" vClass="custom1" length="0.5" width="2.5" minGap="0.3" sigma="0"/>
  <vType id="advertisement" vClass="custom1" length="1.0" width="2.4" minGap="0.3" sigma="0"/>
  <vType id="sc_bicycle" vClass="bicycle" length="1.8" width="0.7" maxSpeed="12" sigma="0"/>
  <vType id="bg_bicycle" vClass="bicycle" length="1.8" width="0.7" maxSpeed="6" sigma="0.3"/>
  <vType id="emergency" vClass="emergency" length="5.5" width="2.1" accel="3.0" decel="6.0" maxSpeed="30" speedFactor="1.6" sigma="0" lcOvertakeRight="1" guiShape="emergency">
    <param key="has.bluelight.device" value="true"/>
  </vType>
  <vType id="emergency_runner" vClass="emergency" length="5.5" width="2.1" accel="3.0" decel="6.0" maxSpeed="30" sigma="0" guiShape="emergency"/>
"""

def background_flows(layout, spec) -> list[tuple[list[str], float]]:
    """(edge route, insertion probability per second) of each background flow: the scenario's
    vehicles/hour per driving lane, shared among the flows that start on the same edge."""
    if spec.background.activity is not None:
        return []  # the activity model keeps the traffic around the ego instead (background.py)
    vph = spec.background.vehicles_per_hour
    vph = DEFAULT_VEHICLES_PER_HOUR if vph is None else vph
    flows = []
    for edges in layout.traffic_edges:
        first = layout.edges[edges[0]]
        share = vph * len(first.driving_lanes) / sum(1 for r in layout.traffic_edges if r[0] == edges[0])
        flows.append((list(edges), min(share / 3600.0, 1.0)))
    return flows


# A worker reuses a network's parsed form across its routes; a long-lived process (a gym training
# loop over many route types) keeps only the most recent ones.
@functools.lru_cache(maxsize=NETS_KEPT)
def load_network(net_path: str) -> tuple:
    """(sumolib net, MapData) of a generated .net.xml."""
    net = read_net(net_path)
    return net, build_map(net)


def _libsumo():
    import libsumo

    return libsumo


class SumoBackend:
    name = "sumo"

    def __init__(self):
        self.ls = None
        self.tmp = None
        self.running = False
        self._vehicle_static: dict[str, tuple] = {}

    # -- reset -----------------------------------------------------------------------------------
    def reset(self, scenario: Scenario, seed: int, ego_size=(EGO_LENGTH, EGO_WIDTH)):
        self.close()
        entry, spec, layout = scenario.entry, scenario.spec, scenario.layout
        net_path = build_network(layout)
        key = str(net_path)
        net, map_data = load_network(key)
        route, ego_edges = build_route(net, map_data, layout)
        self.spec, self.entry, self.map, self.route, self.layout = spec, entry, map_data, route, layout
        self._vehicle_static = {}
        self.ego_length, self.ego_width = ego_size
        self.rng = np.random.default_rng(seed)
        self._start_engine(key, layout, spec, seed)
        self.running = True
        ls = self.ls
        try:
            for _ in range(int(WARMUP_S / STEP_S)):
                ls.simulationStep()
            self._remove_demand_file()  # read by now; a worker killed later leaves nothing in /tmp
            self.t0 = ls.simulation.getTime()
            ls.route.add("ego.route", ego_edges)
            ls.vehicle.add("ego", "ego.route", typeID="ego", depart="now", departPos="0", departSpeed="0")
            ls.vehicle.setSpeedMode("ego", 0)
            ls.vehicle.setLaneChangeMode("ego", 0)
            self.ctx = SumoContext(ls, map_data, route, entry, self.rng, ego_edges, layout.meta,
                                  match_m=TOWN_MATCH_M if layout.net_file else 100.0)
            self.actors = [BEHAVIOURS[a.behaviour](a, self.ctx, i)
                           for i, a in enumerate(spec.actors)]
            setup_events = [m for a in self.actors for m in a.setup()]
            protected = [p for a in self.actors for p in a.protected_points()]
            pts = np.array(protected, dtype=float).reshape(-1, 2)
            # route s of the farthest actor: upstream ends most obstacle scenarios a set distance past it
            self.actors_end_s = float(route.polyline.project(pts)[0].max()) if len(pts) else float(route.s[-1])
            self._clear_start(route.points[0], protected)
            self.background = None
            if spec.background.activity is not None:
                self.background = BackgroundActivity(self.ctx, spec.background.activity,
                                                     *activity_topology(net, layout, ego_edges), protected)
                setup_events += self.background.setup(route.points[0])
            self._tls_lanes()
            x, y = route.points[0]
            yaw = float(route.heading[0])
            self.tracker = RouteTracker(route)
            self.progress = 0.0
            self.triggered_at = None
            self._place_ego(EgoState(x, y, yaw, 0.0, length=self.ego_length, width=self.ego_width))
            ls.simulationStep()
        except EngineError:
            raise
        except Exception as e:
            raise EngineError(f"{self.name} failed while setting up route {entry.id}: {e}") from e
        self.step_count = 0
        ego = EgoState(x, y, yaw, 0.0, length=self.ego_length, width=self.ego_width)
        return map_data, route, self._scene(ego, tuple(setup_events))

    def _start_engine(self, net_path: str, layout, spec, seed: int) -> None:
        """Start the traffic engine on the network; self.ls then speaks TraCI."""
        self.tmp = Path(tempfile.mkdtemp(prefix="caad-sumo-"))
        rou = self.tmp / "episode.rou.xml"
        rou.write_text(self._demand(layout, spec))
        self.ls = _libsumo()
        try:
            self.ls.start(["sumo", "-n", net_path, "-r", str(rou), "--seed", str(seed % (2**31)), *SUMO_OPTIONS])
        except Exception as e:  # libsumo raises its own exception types
            raise EngineError(f"SUMO failed to start: {e}") from e
        self._shift_signal_cycles(seed)

    def _remove_demand_file(self) -> None:
        if self.tmp is not None:
            shutil.rmtree(self.tmp, ignore_errors=True)
            self.tmp = None

    def _shift_signal_cycles(self, seed: int) -> None:
        """Start every light at a seeded point of its cycle: a CARLA town's lights are wherever their
        cycle has got to when the route begins. A scenario that sets a light overrides it."""
        rng = np.random.default_rng([seed % (2**32), 0x715])  # own stream: the scenario's draws stay as they were
        tl = self.ls.trafficlight
        for tls in tl.getIDList():
            durations = [p.duration for p in tl.getAllProgramLogics(tls)[0].phases]
            at = float(rng.uniform(0.0, sum(durations)))
            k = 0
            while at >= durations[k]:
                at -= durations[k]
                k += 1
            tl.setPhase(tls, k)
            tl.setPhaseDuration(tls, durations[k] - at)

    def _demand(self, layout, spec) -> str:
        lines = ["<routes>", VTYPES.format(length=self.ego_length, width=self.ego_width)]
        flows = []
        for k, (edges, per_second) in enumerate(background_flows(layout, spec)):
            lines.append(f'  <route id="bg.r{k}" edges="{" ".join(edges)}"/>')
            if per_second > 0:
                flows.append(f'  <flow id="bg.{k}" type="bg" route="bg.r{k}" begin="0" end="100000" '
                             f'probability="{per_second:.5f}" departLane="random" departSpeed="max"/>')
        lines += flows + ["</routes>", ""]
        return "\n".join(lines)

    def _clear_start(self, ego_xy, protected):
        """Background vehicles standing where the ego or a scenario actor starts are removed."""
        ls = self.ls
        for vid in ls.vehicle.getIDList():
            if not vid.startswith("bg."):
                continue
            x, y = ls.vehicle.getPosition(vid)
            if math.hypot(x - ego_xy[0], y - ego_xy[1]) < 25.0 or any(
                    math.hypot(x - p[0], y - p[1]) < 15.0 for p in protected):
                ls.vehicle.remove(vid)

    def _tls_lanes(self):
        """For each traffic-light stop line, the link indices of its lane in its TLS state string."""
        self.tls_links = {}
        for sl in self.map.stop_lines:
            if sl.kind == "traffic_light":
                idx = [lk.link_index for lk in self.map.links if lk.from_lane == sl.lane_id and lk.tls_id == sl.tls_id]
                self.tls_links[sl.id] = (sl.tls_id, idx)
        self.tls_via = {lk.via[0]: (lk.tls_id, lk.link_index) for lk in self.map.links if lk.tls_id and lk.via}

    # -- step ------------------------------------------------------------------------------------
    def _place_ego(self, ego: EgoState):
        fx, fy, angle = sumo_pose(ego.x, ego.y, ego.yaw, ego.length)
        self.ctx.move("ego", fx, fy, angle, keep_route=3)
        self.ls.vehicle.setSpeed("ego", max(float(ego.speed), 0.0))

    def step(self, ego: EgoState) -> Scene:
        if not self.running:
            raise EngineError("step() before reset()")
        try:
            self.progress = self.tracker.update(ego.xy)
            t = self.ls.simulation.getTime() - self.t0
            events = []
            for a in self.actors:
                events += a.update(self.progress, t)
            if self.background is not None:
                if self.background.opposite_active and any(a.ends_opposite_traffic for a in self.actors):
                    self.background.opposite_active = False
                    events.append("background activity: no more opposite traffic (a scenario's flow takes the lane)")
                events += self.background.update(self.progress, t, ego)
            if self.triggered_at is None and self.progress >= self.entry.trigger_at_m:
                self.triggered_at = t
                events.append(f"scenario {self.entry.scenario_name} triggered")
            self._place_ego(ego)
            self.ls.simulationStep()
        except Exception as e:
            raise EngineError(f"{self.name} step failed: {e}") from e
        self.step_count += 1
        return self._scene(ego, tuple(events))

    def _scenario_state(self) -> ScenarioState:
        flags = self.spec.flags
        started = self.triggered_at is not None
        end_after, end_past = flags.end_after_trigger_m, flags.end_past_actors_m
        ended = started and ((end_after is not None and self.progress >= self.entry.trigger_at_m + float(end_after))
                             or (end_past is not None and self.progress >= self.actors_end_s + float(end_past)))
        running = started and not ended
        updates = {}
        for a in self.actors:
            updates.update(a.scenario_state())
        return ScenarioState(started_at=self.triggered_at, running=running,
                             actor_blocked_test=not (running and flags.timeout_scenario),
                             wrong_direction_test=not (running and flags.opposite_lane_allowed),
                             **updates)

    def _scene(self, ego: EgoState, events) -> Scene:
        ls, v = self.ls, self.ls.vehicle
        ids = [vid for vid in v.getIDList() if vid != "ego"]
        # What does not change while a vehicle lives (kind, type, size) is read once; ids are never
        # reused within an episode, and a vehicle that leaves is forgotten.
        known = self._vehicle_static
        self._vehicle_static = static = {vid: known.get(vid) or self._read_static(vid) for vid in ids}
        cols: dict[str, list] = {k: [] for k in Agents.__dataclass_fields__}
        for vid in ids:
            kind, type_id, role, length, width, emergency = static[vid]
            fx, fy = v.getPosition(vid)
            angle = math.radians(v.getAngle(vid))
            cols["ids"].append(vid)
            cols["kind"].append(kind)
            cols["type_id"].append(type_id)
            cols["role"].append(role)
            cols["x"].append(fx - 0.5 * length * math.sin(angle))
            cols["y"].append(fy - 0.5 * length * math.cos(angle))
            cols["yaw"].append(math.radians(90.0) - angle)
            cols["speed"].append(v.getSpeed(vid))
            cols["length"].append(length)
            cols["width"].append(width)
            # the blue-light bit blinks; an emergency vehicle with its device on counts as lit throughout
            bits = v.getSignals(vid)
            cols["emergency_lights"].append(emergency or bool(bits & BLUE_LIGHT_BIT))
            cols["door_open"].append(False)
            # SUMO blinks 7 s before a turn at a junction (and for a lane change it wants); both: hazards
            cols["turn_signal"].append(int(bool(bits & BLINKER_LEFT_BIT)) - int(bool(bits & BLINKER_RIGHT_BIT)))
        p = ls.person
        for pid in p.getIDList():
            x, y = p.getPosition(pid)
            for k, val in (("ids", pid), ("kind", "pedestrian"), ("type_id", "walker.pedestrian"),
                           ("role", "scenario" if pid.startswith("sc.") else "background"), ("x", x), ("y", y),
                           ("yaw", math.radians(90.0 - p.getAngle(pid))), ("speed", p.getSpeed(pid)),
                           ("length", p.getLength(pid)), ("width", p.getWidth(pid)), ("emergency_lights", False),
                           ("door_open", False), ("turn_signal", 0)):
                cols[k].append(val)
        for a in self.actors:
            for row in a.agent_rows():
                for k in cols:
                    cols[k].append(row_value(row, k))
        signals, link_states, tls_state = {}, {}, {}
        for sl in self.map.stop_lines:
            if sl.kind == "stop_sign":
                signals[sl.id] = "stop"
                continue
            tls, idx = self.tls_links[sl.id]
            if tls not in tls_state:
                tls_state[tls] = ls.trafficlight.getRedYellowGreenState(tls)
            chars = [tls_state[tls][i] for i in idx if i < len(tls_state[tls])]
            signals[sl.id] = "green" if any(c in "Gg" for c in chars) else "yellow" if any(c in "yY" for c in chars) else "red"
        for via, (tls, i) in self.tls_via.items():
            if tls in tls_state and i < len(tls_state[tls]):
                link_states[via] = tls_state[tls][i]
        time = round(self.step_count * STEP_S, 6)
        return Scene(step=self.step_count, time=time, ego=ego, agents=Agents.from_columns(cols), signals=signals,
                     scenario=self._scenario_state(), link_states=link_states, scenario_events=events)

    def _read_static(self, vid: str) -> tuple:
        """(kind, CARLA-style type id, role, length, width, emergency class) of a vehicle."""
        ls = self.ls
        vclass = ls.vehicle.getVehicleClass(vid)
        vtype = ls.vehicle.getTypeID(vid).split("@")[0]
        static = vid.startswith("st.")
        return ("static" if static else KIND_OF_CLASS.get(vclass, "car"),
                f"static.prop.{vtype}" if static else f"vehicle.{vtype}", ROLE_OF_PREFIX.get(vid[:3], "scenario"),
                ls.vehicle.getLength(vid), ls.vehicle.getWidth(vid), vclass == "emergency")

    def close(self):
        if self.running and self.ls is not None:
            with contextlib.suppress(Exception):
                self.ls.close()
        self.running = False
        self._remove_demand_file()
