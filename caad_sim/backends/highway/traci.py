"""The part of TraCI that caad-sim's scenario actors and backend speak, played by highway-env.

The actors in caad_sim/actors/ drive their vehicles through TraCI calls (vehicle.add,
moveToXY, setSpeed, ...). This module answers the same calls on a highway-env Road, so one set of
scenario scripts runs on both engines. Conventions follow SUMO: positions are front bumpers,
angles are degrees clockwise from north, a lane position is the front bumper's arc length.

highway-env traps handled (research notes, highway_env.md): our own IDM subclass with every
constant re-declared (no global class mutation), sizes set per vehicle with the collision
diagonal recomputed, speeds never negative, `neighbour_vehicles_connected_lanes=True`, and the ego
given a target speed so that MOBIL does not treat it as a wall."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET

import numpy as np
from highway_env.road.road import Road
from highway_env.vehicle.behavior import IDMVehicle
from highway_env.vehicle.kinematics import Vehicle

from caad_sim import EGO_LENGTH, EGO_WIDTH, STEP_S
from caad_sim.backends.highway.network import RoadGraph


def vtype_table(vtypes_xml: str) -> dict[str, dict]:
    """The SUMO vType definitions (shared with the SUMO backend) as plain numbers."""
    root = ET.fromstring(f"<r>{vtypes_xml.format(length=EGO_LENGTH, width=EGO_WIDTH)}</r>")
    table = {}
    for t in root.iter("vType"):
        a = t.attrib
        table[a["id"]] = {"vclass": a.get("vClass", "passenger"), "length": float(a.get("length", 5.0)),
                          "width": float(a.get("width", 1.8)), "accel": float(a.get("accel", 2.6)),
                          "decel": float(a.get("decel", 4.5)), "max_speed": float(a.get("maxSpeed", 55.0)),
                          "speed_factor": float(a.get("speedFactor", 1.0))}
    for d in root.iter("vTypeDistribution"):
        table[d.attrib["id"]] = {"distribution": d.attrib["vTypes"].split(),
                                 "probabilities": [float(p) for p in d.attrib["probabilities"].split()]}
    return table


class _Driven:
    """What every vehicle of ours carries on top of highway-env's state."""

    def _init_caad(self, vid: str, vtype: str, spec: dict):
        self.caad_id, self.vtype, self.spec = vid, vtype, spec
        self.LENGTH, self.WIDTH = spec["length"], spec["width"]
        self.diagonal = math.hypot(self.LENGTH, self.WIDTH)  # the collision broad phase caches it
        self.pose_cmd = None  # (x, y, yaw) from moveToXY, applied at the next step
        self.forced_speed = None  # setSpeed
        self.speed_mode = 31
        self.decel = spec["decel"]
        self.odometer = 0.0
        self.route_end = None  # (from, to) of the last road of its route

    def _apply_pose(self, dt: float) -> bool:
        if self.pose_cmd is None:
            return False
        x, y, yaw = self.pose_cmd
        moved = self.lane_index is None or x != self.position[0] or y != self.position[1] or yaw != self.heading
        self.position = np.array([x, y], dtype=float)
        self.heading = yaw
        if self.forced_speed is not None:
            self.speed = max(self.forced_speed, 0.0)
        self.odometer += self.speed * dt
        self.pose_cmd = None
        if moved:  # props are held at the same pose every step: their lane does not change
            self.on_state_update()
        return True


class CaadIDM(_Driven, IDMVehicle):
    """IDM + MOBIL with every constant declared here, so nothing another environment writes on
    IDMVehicle's class attributes can change our traffic."""

    ACC_MAX = 6.0
    COMFORT_ACC_MAX = 3.0
    COMFORT_ACC_MIN = -5.0
    DISTANCE_WANTED = 2.5
    TIME_WANTED = 1.2
    DELTA = 4.0
    DELTA_RANGE = [3.5, 4.5]
    POLITENESS = 0.0
    LANE_CHANGE_MIN_ACC_GAIN = 0.2
    LANE_CHANGE_MAX_BRAKING_IMPOSED = 2.0
    LANE_CHANGE_DELAY = 1.0
    MAX_SPEED = 40.0
    MIN_SPEED = 0.0

    def desired_gap(self, ego_vehicle, front_vehicle=None, projected=True):
        # highway-env measures gaps centre to centre; DISTANCE_WANTED here is bumper to bumper, as SUMO's minGap
        return super().desired_gap(ego_vehicle, front_vehicle, projected) + 0.5 * (ego_vehicle.LENGTH + front_vehicle.LENGTH)

    def act(self, action=None):
        if self.pose_cmd is not None or self.crashed:
            self.action = {"steering": 0.0, "acceleration": 0.0}
            return
        super().act()
        if self.forced_speed is not None:  # setSpeed: reach it at once, within the vehicle's limits
            brake = 9.0 if self.speed_mode == 0 else self.decel
            want = float(np.clip((self.forced_speed - self.speed) / STEP_S, -brake, self.spec["accel"]))
            idm = self.action["acceleration"]
            self.action["acceleration"] = want if self.speed_mode & 1 == 0 else min(want, idm)

    def step(self, dt):
        if self._apply_pose(dt):
            return
        if self.speed + self.action["acceleration"] * dt < 0.0:  # stop, never reverse
            self.action["acceleration"] = -self.speed / dt
        super().step(dt)
        self.speed = max(self.speed, 0.0)
        self.odometer += self.speed * dt


class Puppet(_Driven, Vehicle):
    """A vehicle only ever placed by moveToXY: the ego and standing props."""

    MIN_SPEED = 0.0

    def act(self, action=None):
        self.action = {"steering": 0.0, "acceleration": 0.0}

    def step(self, dt):
        if not self._apply_pose(dt):
            self.odometer += self.speed * dt


class _Domain:
    def __init__(self, sim: HighwayTraci):
        self.sim = sim


class _VehicleDomain(_Domain):
    def getIDList(self):
        return list(self.sim.vehicles)

    def _v(self, vid):
        return self.sim.vehicles[vid]

    def add(self, vid, routeID, typeID="bg", departLane="first", departPos="base", departSpeed="0", depart=None, **_):
        self.sim.add_vehicle(vid, self.sim.routes[routeID], typeID, departLane, departPos, departSpeed)

    def remove(self, vid, reason=None):
        self.sim.remove(vid)

    def moveToXY(self, vid, edgeID, lane, x, y, angle=-1073741824.0, keepRoute=1, matchThreshold=100):
        v = self._v(vid)
        yaw = math.radians(90.0 - angle)
        v.pose_cmd = (x - 0.5 * v.LENGTH * math.cos(yaw), y - 0.5 * v.LENGTH * math.sin(yaw), yaw)

    def setSpeed(self, vid, speed):
        v = self._v(vid)
        v.forced_speed = None if speed < 0 else float(speed)
        if isinstance(v, Puppet) and speed >= 0:
            v.speed = float(speed)
            v.target_speed = max(float(speed), 1.0)

    def setPreviousSpeed(self, vid, speed):
        self._v(vid).speed = float(speed)  # its speed now, whatever its acceleration allows

    def setMaxSpeed(self, vid, speed):
        v = self._v(vid)
        if hasattr(v, "target_speed"):
            v.target_speed = float(speed)

    def setLaneChangeMode(self, vid, mode):
        v = self._v(vid)
        if hasattr(v, "enable_lane_change"):
            # MOBIL's changes are all discretionary: only a mode with more than SUMO's strategic bit allows them
            v.enable_lane_change = (int(mode) & ~1) != 0

    def setSpeedMode(self, vid, mode):
        self._v(vid).speed_mode = int(mode)

    def setDecel(self, vid, decel):
        self._v(vid).decel = float(decel)

    def getSpeed(self, vid):
        return float(self._v(vid).speed)

    def getPosition(self, vid):
        v = self._v(vid)
        return (float(v.position[0] + 0.5 * v.LENGTH * math.cos(v.heading)),
                float(v.position[1] + 0.5 * v.LENGTH * math.sin(v.heading)))

    def getAngle(self, vid):
        return float((90.0 - math.degrees(self._v(vid).heading)) % 360.0)

    def getLaneID(self, vid):
        v = self._v(vid)
        return self.sim.graph.lane_of.get(v.lane_index, "") if v.lane_index else ""

    def getRoadID(self, vid):
        lane = self.getLaneID(vid)
        return lane.rsplit("_", 1)[0] if lane else ""

    def getLanePosition(self, vid):
        v = self._v(vid)
        front = np.array(self.getPosition(vid))
        return float(v.lane.local_coordinates(front)[0]) if v.lane is not None else 0.0

    def getDistance(self, vid):
        return float(self._v(vid).odometer)

    def getLength(self, vid):
        return float(self._v(vid).LENGTH)

    def getWidth(self, vid):
        return float(self._v(vid).WIDTH)

    def getVehicleClass(self, vid):
        return self._v(vid).spec["vclass"]

    def getTypeID(self, vid):
        return self._v(vid).vtype

    def getSignals(self, vid):
        return 0


class _RouteDomain(_Domain):
    def add(self, rid, edges):
        self.sim.routes[rid] = list(edges)


class _VTypeDomain(_Domain):
    def getLength(self, t):
        return self.sim.vtypes[t]["length"]

    def getWidth(self, t):
        return self.sim.vtypes[t]["width"]

    def getMaxSpeed(self, t):
        return self.sim.vtypes[t]["max_speed"]

    def getDecel(self, t):
        return self.sim.vtypes[t]["decel"]


class _LaneDomain(_Domain):
    def getLength(self, lane_id):
        from caad_sim.geometry.polyline import Polyline

        return float(Polyline(self.sim.map.lanes[lane_id].centreline).length)


class _SimulationDomain(_Domain):
    def getTime(self):
        return self.sim.time

    def getPendingVehicles(self):
        return []


class _PersonDomain(_Domain):
    def getIDList(self):
        return []  # pedestrians are scenario agents drawn by the actors themselves


class HighwayTraci:
    """One highway-env Road, driven through TraCI's vocabulary."""

    def __init__(self, map_data, graph: RoadGraph, vtypes: dict, flows: list, seed: int):
        self.map, self.graph, self.vtypes = map_data, graph, vtypes
        self.rng = np.random.default_rng(seed)
        self.road = Road(network=graph.network, np_random=np.random.default_rng(seed + 1), record_history=False,
                         neighbour_vehicles_connected_lanes=True)
        self.vehicles: dict[str, object] = {}
        self.routes: dict[str, list[str]] = {}
        self.flows = [(edges, p) for edges, p in flows if p > 0]
        self.flow_count = 0
        self.time = 0.0
        self.vehicle, self.route, self.vehicletype = _VehicleDomain(self), _RouteDomain(self), _VTypeDomain(self)
        self.lane, self.simulation, self.person = _LaneDomain(self), _SimulationDomain(self), _PersonDomain(self)

    # --- vehicles ---------------------------------------------------------------------------
    def _type(self, type_id: str) -> tuple[str, dict]:
        spec = self.vtypes[type_id]
        if "distribution" in spec:
            type_id = str(self.rng.choice(spec["distribution"], p=spec["probabilities"]))
            spec = self.vtypes[type_id]
        return type_id, spec

    def add_vehicle(self, vid, edges, type_id, depart_lane, depart_pos, depart_speed):
        type_id, spec = self._type(type_id)
        edge = edges[0]
        lanes = [lid for lid in self.graph.index_of if lid.rsplit("_", 1)[0] == edge]
        if depart_lane in ("random", "best", "free"):
            drivable = sorted(lid for lid in lanes if self.map.lanes[lid].kind == "driving")
            lane_id = drivable[int(self.rng.integers(len(drivable)))]
        else:
            k = 0 if depart_lane in ("first", None) else int(depart_lane)
            lane_id = f"{edge}_{k}"
        index = self.graph.index_of[lane_id]
        lane = self.graph.network.get_lane(index)
        # SUMO's departPos is the front bumper's position along the lane; "base" puts the car at its start
        s = 0.0 if depart_pos in ("base", None) else max(float(depart_pos) - 0.5 * spec["length"], 0.0)
        xy, heading = lane.position(s, 0.0), lane.heading_at(s)
        lane_speed = lane.speed_limit * spec["speed_factor"]
        speed = min(lane_speed, spec["max_speed"]) if depart_speed == "max" else float(depart_speed)
        placed_only = vid == "ego" or spec["vclass"] == "custom1"  # the ego and parked props: moveToXY only
        v = Puppet(self.road, xy, heading, speed) if placed_only else \
            CaadIDM(self.road, xy, heading, speed, target_lane_index=index)
        v._init_caad(vid, type_id, spec)
        v.lane_index, v.lane = index, lane
        if not placed_only:
            v.target_speed = min(lane_speed * float(np.clip(self.rng.normal(1.0, 0.1), 0.8, 1.2)), spec["max_speed"]) \
                if vid.startswith("bg.") else min(lane_speed, spec["max_speed"])
            v.route = self.graph.edge_route(edges)
            v.route_end = v.route[-1][:2]
        else:
            v.target_speed = max(speed, 1.0)  # MOBIL reads the ego's target speed
        # No collision physics, as SUMO runs with --collision.action warn: a crashed highway-env car
        # stops for good and jams the road; the ego's collisions are the criteria's business.
        v.check_collisions = v.collidable = False
        self.road.vehicles.append(v)
        self.vehicles[vid] = v

    def remove(self, vid):
        v = self.vehicles.pop(vid)
        self.road.vehicles.remove(v)

    def _spawn_flows(self):
        for k, (edges, per_second) in enumerate(self.flows):
            if self.rng.random() >= per_second * STEP_S:
                continue
            lanes = sorted(lid for lid in self.graph.index_of
                           if lid.rsplit("_", 1)[0] == edges[0] and self.map.lanes[lid].kind == "driving")
            lane_id = lanes[int(self.rng.integers(len(lanes)))]
            lane = self.graph.network.get_lane(self.graph.index_of[lane_id])
            gap = min((lane.local_coordinates(v.position)[0] for v in self.road.vehicles
                       if v.lane_index == self.graph.index_of[lane_id]), default=1e9)
            if gap < 12.0:
                continue  # the lane's entry is occupied: SUMO too would delay the insertion
            vid = f"bg.{k}.{self.flow_count}"
            self.flow_count += 1
            self.routes[f"{vid}.route"] = list(edges)
            self.add_vehicle(vid, edges, "bg", lane_id.rsplit("_", 1)[1], "base", "max")
            v = self.vehicles[vid]
            if gap < 60.0:
                v.speed = min(v.speed, math.sqrt(2.0 * 3.0 * max(gap - 8.0, 0.0)))

    def _arrivals(self):
        for vid, v in list(self.vehicles.items()):
            if v.route_end is None or v.lane_index is None:
                continue
            if v.lane_index[:2] == v.route_end or not self.graph.network.graph.get(v.lane_index[1]):
                s, _ = v.lane.local_coordinates(v.position)
                if s > v.lane.length - 0.5 * v.LENGTH:
                    self.remove(vid)

    # --- TraCI top level --------------------------------------------------------------------
    def simulationStep(self):
        self._spawn_flows()
        self.road.act()
        self.road.step(STEP_S)
        self._arrivals()
        self.time = round(self.time + STEP_S, 6)

    def close(self):
        self.vehicles.clear()
        self.road.vehicles.clear()
