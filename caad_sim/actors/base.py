"""What every scenario actor shares: the context it plays in (the engine's TraCI calls, the map, the
route), the Actor base class, the registry that names each actor with its schema, and the helpers
that place and time vehicles along the route."""


from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from caad_sim.core.engine import JunctionTraci
from caad_sim.core.types import MapData, Route
from caad_sim.geometry.polyline import Polyline
from caad_sim.scenario import models
from caad_sim.scenario.spec import RouteEntry


@dataclass
class SumoContext:
    ls: JunctionTraci  # libsumo itself, or an engine that answers the same calls (core/engine.py)
    map: MapData
    route: Route
    entry: RouteEntry
    rng: np.random.Generator
    ego_edges: list[str]
    road: dict  # what the road template says of the road it laid out (RoadLayout.meta: turn, approaches, ...)
    # m within which SUMO maps a placed vehicle to a lane: its default on a template's few lanes; less
    # on a CARLA town, where the default radius takes in hundreds of lanes and a call costs ~0.7 ms
    match_m: float = 100.0

    def move(self, vid: str, x: float, y: float, angle: float, keep_route: int = 2, edge: str = "",
             lane: int = -1) -> None:
        """Place a vehicle at a front-bumper pose (SUMO's moveToXY)."""
        self.ls.vehicle.moveToXY(vid, edge, lane, x, y, angle, keepRoute=keep_route, matchThreshold=self.match_m)


def sumo_pose(x, y, yaw, length):
    """Centre pose -> SUMO's front-bumper position and angle (degrees, 0 = north, clockwise)."""
    fx, fy = x + 0.5 * length * np.cos(yaw), y + 0.5 * length * np.sin(yaw)
    return float(fx), float(fy), float((90.0 - np.degrees(yaw)) % 360.0)


def route_lane_position(ctx: SumoContext, s: float) -> tuple[str, float, np.ndarray, float]:
    """(lane id, position along that lane, point, heading) of the route at arc length s."""
    i = int(np.clip(np.searchsorted(ctx.route.s, s), 0, len(ctx.route.s) - 1))
    lane_id = ctx.route.lane_ids[i]
    k = i
    while ctx.map.lanes[lane_id].in_junction and k > 0:  # SUMO can't insert on junction lanes
        k -= 1
        lane_id = ctx.route.lane_ids[k]
    lane = ctx.map.lanes[lane_id]
    pos, _ = Polyline(lane.centreline).project(ctx.route.points[i])
    return lane_id, float(pos), ctx.route.points[i], float(ctx.route.heading[i])


def _gap(value: models.Span | float | str, rng) -> float:
    """A value drawn from a span (a gap, a walker's speed), or the number itself."""
    if isinstance(value, models.Span):
        return float(rng.uniform(value.lo, value.hi))
    return float(value)


def _gap_text(value: models.Span | float | str) -> str:
    return f"{value.lo:g}-{value.hi:g} m" if isinstance(value, models.Span) else f"{float(value):g} m"


class Actor:
    """A scenario actor. `spec` is its behaviour's typed model (models.py) as the route plays it:
    every '$name' already the route's value (builder.route_spec), every absent key its default."""

    triggered = False
    ends_opposite_traffic = False  # set once it takes over the opposite lane (upstream's ChangeOppositeBehavior)

    def __init__(self, spec, ctx: SumoContext, index: int):
        self.spec, self.ctx, self.index = spec, ctx, index

    def setup(self) -> list[str]:
        return []

    def update(self, progress: float, time: float) -> list[str]:
        return []

    def protected_points(self) -> list[np.ndarray]:
        """Places where background vehicles must not stand when the episode starts."""
        return []

    def agent_rows(self) -> list[dict]:
        """Agents this actor plays outside SUMO (pedestrians, an open door), for the Scene."""
        return []

    def scenario_state(self) -> dict:
        """This actor's fields of the step's ScenarioState (emergency_vehicle, control_noise)."""
        return {}


# SUMO speed mode with every check off; bit 5 set, because 0 still yields to foes already on the junction
IGNORE_EVERYONE = 32
BLIND_PREFIX = "fl."  # vehicles of a blind flow: the Scene gives them the role "flow"
INSERT_MARGIN = 1.0  # m beyond the braking distance that SUMO insists on before a junction without priority


def _box_of(ls, vid: str) -> np.ndarray:
    """(x, y, yaw, length, width) of a SUMO vehicle, centred."""
    fx, fy = ls.vehicle.getPosition(vid)
    yaw = np.radians(90.0 - ls.vehicle.getAngle(vid))
    length, width = ls.vehicle.getLength(vid), ls.vehicle.getWidth(vid)
    return np.array([fx - 0.5 * length * np.cos(yaw), fy - 0.5 * length * np.sin(yaw), yaw, length, width])


EGO_LOOKAHEAD = 70.0  # m ahead within which a flow driver reacts to the ego in its lane
EGO_STANDOFF = 30.0  # m it stops short of the ego's front: room to finish a pass round an obstacle
PASSING_MARGIN = 0.3  # m a driver keeps each side when it squeezes past an ego that reaches into its lane
FLOW_DECEL = 4.0  # m/s^2 it brakes at, within SUMO's default 4.5


class BrakeForEgo:
    """Drivers that brake for an ego reaching into their lane ahead of them, head-on included, as
    CARLA's traffic manager and BasicAgents do for anything on their path (SUMO's own drivers only
    see vehicles going their way): each such driver slows to stop EGO_STANDOFF m short of the
    ego's front, at most at FLOW_DECEL, measured along its lane (so on curves too); the others
    drive on freely. One that still has room beside the ego's body squeezes by."""

    def __init__(self, ctx: SumoContext):
        self.ctx = ctx
        self.braking: set[str] = set()
        self._lines: dict[str, Polyline] = {}

    def update(self, vids, top_speed) -> None:
        """`vids`: the drivers to look after; `top_speed(vid)`: the speed each may brake from."""
        ls, lanes = self.ctx.ls, self.ctx.map.lanes
        if "ego" not in ls.vehicle.getIDList():
            return
        fx, fy = ls.vehicle.getPosition("ego")
        yaw = np.radians(90.0 - ls.vehicle.getAngle("ego"))
        half_l, half_w = 0.5 * ls.vehicle.getLength("ego"), 0.5 * ls.vehicle.getWidth("ego")
        centre = np.array([fx - half_l * np.cos(yaw), fy - half_l * np.sin(yaw)])
        for vid in vids:
            lane_id = ls.vehicle.getLaneID(vid)
            if lane_id not in lanes:
                continue  # on a junction's internal lane
            if lane_id not in self._lines:
                self._lines[lane_id] = Polyline(lanes[lane_id].centreline)
            s_ego, side = self._lines[lane_id].project(centre)
            ahead = float(s_ego) - ls.vehicle.getLanePosition(vid)
            # how far the ego's body reaches into the lane; a driver with room left beside it goes by
            reach = 0.5 * lanes[lane_id].width + half_w - abs(float(side))
            if 0.0 < ahead < EGO_LOOKAHEAD and reach > lanes[lane_id].width - ls.vehicle.getWidth(vid) - 2 * PASSING_MARGIN:
                room = max(ahead - half_l - EGO_STANDOFF, 0.0)
                ls.vehicle.setSpeed(vid, min(float(np.sqrt(2.0 * FLOW_DECEL * room)), top_speed(vid)))
                self.braking.add(vid)
            elif vid in self.braking:
                ls.vehicle.setSpeed(vid, -1)  # back to its own car-following
                self.braking.discard(vid)


BEHAVIOURS: dict[str, type] = {}  # behaviour name -> its actor class, filled by @behaviour


def behaviour(spec_model):
    """Register an actor class as the one that plays `spec_model`'s behaviour (one of
    scenario/models.py's ACTOR_MODELS): the schema a scenario file's actor is validated with and the
    class that plays it are named together, so the two registries cannot drift."""
    name = spec_model.model_fields["behaviour"].annotation.__args__[0]
    if models.ACTOR_MODELS.get(name) is not spec_model:
        raise ImportError(f"{spec_model.__name__}: not a schema of scenario/models.py's ACTOR_MODELS")

    def register(cls):
        if name in BEHAVIOURS:
            raise ImportError(f"two actors for the behaviour {name!r}: {BEHAVIOURS[name].__name__}, {cls.__name__}")
        BEHAVIOURS[name] = cls
        return cls

    return register


def _route_pose(ctx: SumoContext, s: float, lateral: float):
    """Point and heading on the route at arc length s, shifted `lateral` m to its left."""
    r = ctx.route
    if s < 0.0:  # behind the route's start: straight back along its first heading
        heading = float(r.heading[0])
        xy = r.points[0] + s * np.array([np.cos(heading), np.sin(heading)])
    elif s > r.s[-1]:  # past its end: straight on along its last heading
        heading = float(r.heading[-1])
        xy = r.points[-1] + (s - r.s[-1]) * np.array([np.cos(heading), np.sin(heading)])
    else:
        xy, heading = r.polyline.interpolate(s)
        heading = float(heading)
    return xy + lateral * np.array([-np.sin(heading), np.cos(heading)]), heading


def _start_lane_pose(ctx: SumoContext, s: float, lateral: float):
    """Like _route_pose, along the lane the route starts on (a parking spot's row of cars stays in
    the parking lane while the route pulls out of it)."""
    line = Polyline(ctx.map.lanes[ctx.route.lane_ids[0]].centreline)
    s0, _ = line.project(ctx.route.points[0])
    at = float(s0) + s
    xy, heading = line.interpolate(min(max(at, 0.0), line.length))
    heading = float(heading)
    xy = np.asarray(xy) + (at - min(max(at, 0.0), line.length)) * np.array([np.cos(heading), np.sin(heading)])
    return xy + lateral * np.array([-np.sin(heading), np.cos(heading)]), heading


def _ego_state(ls):
    if "ego" not in ls.vehicle.getIDList():
        return None
    return ls.vehicle.getSpeed("ego")


def arrives_within(ls, gap: float, tta_s: float, within_m: float) -> bool:
    """Upstream's InTimeToArrivalToLocation or InTriggerDistanceToLocation, whichever comes first:
    the ego, at its present speed, reaches a point `gap` m ahead within `tta_s`, or is `within_m` of it."""
    return gap <= max((_ego_state(ls) or 0.0) * tta_s, within_m)
