"""Road templates: one builder per template, shared by every scenario type that needs it.

A template turns the scenario's `road` block and the route entry (length, turn angle) into a
RoadLayout: nodes, edges with explicit lane lists, optional explicit connections, and the ego's
lane-level path. The layout is backend-agnostic; backends/sumo turns it into plain XML for netconvert.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TypeVar, get_args

import numpy as np
from pydantic import BaseModel

from caad_sim.core.errors import SpecError
from caad_sim.scenario import models
from caad_sim.scenario.models import FRONT_MARGIN

A = TypeVar("A", bound=BaseModel)  # an actor's spec

SIDEWALK_WIDTH = 2.0
BIKE_WIDTH = 1.5
PARKING_WIDTH = 2.5
BACK_MARGIN = 60.0  # m of road behind the ego's start, where background traffic comes from


@dataclass
class LaneSpec:
    kind: str  # driving | parking | bike | sidewalk
    width: float

    @property
    def allow(self) -> str | None:
        return {"sidewalk": "pedestrian", "bike": "bicycle", "parking": "custom1"}.get(self.kind)


@dataclass
class EdgeSpec:
    id: str
    from_node: str
    to_node: str
    shape: np.ndarray  # (N, 2) including the end nodes
    lanes: list[LaneSpec]  # index 0 = rightmost
    speed: float
    priority: int = 1

    def driving_index(self, k: int) -> int:
        """SUMO lane index of the k-th driving lane from the right."""
        idx = [i for i, lane in enumerate(self.lanes) if lane.kind == "driving"]
        if not 0 <= k < len(idx):
            raise IndexError(f"edge {self.id} has {len(idx)} driving lanes, not lane {k}")
        return idx[k]

    @property
    def driving_lanes(self) -> list[int]:
        return [i for i, lane in enumerate(self.lanes) if lane.kind == "driving"]


@dataclass
class Leg:
    """One piece of the ego's path: a lane of an edge, until `until` m along it (None = to its end)."""

    edge: str
    lane: int  # SUMO lane index
    until: float | None = None
    change_length: float = 30.0  # m over which the change to the next leg's lane is blended


class RoadError(ValueError):
    """A road block a template cannot lay out (the scenario file is named by build_layout)."""

    def __init__(self, field: str, expected: str, got):
        super().__init__(f"road.{field}: expected {expected}, got {got!r}")
        self.field, self.expected, self.got = field, expected, got


@dataclass
class RoadLayout:
    template: str
    nodes: list[dict]  # id, x, y, type
    edges: dict[str, EdgeSpec]
    connections: list[dict] = field(default_factory=list)  # from, to, fromLane, toLane
    ego_legs: list[Leg] = field(default_factory=list)
    ego_start: float = BACK_MARGIN  # m along the first leg's lane
    route_length: float = 100.0
    junction: str = ""  # the junction the scenario is about, if any
    # Edges with background traffic and how many vehicles/hour each driving lane gets
    traffic_edges: list[list[str]] = field(default_factory=list)  # each an edge route for a flow
    meta: dict = field(default_factory=dict)
    net_file: str = ""  # a network converted beforehand (a CARLA town, scenario/towns.py): netconvert is not run


TEMPLATES: dict[str, Callable] = {}  # template name -> the function that lays it out, filled by @template


def template(block_model: type[models.Strict]):
    """Register the function that lays out `block_model`'s template (one of models.py's
    ROAD_TEMPLATES): the schema a scenario file's road block is validated with and the code that
    builds it are named together."""
    name = get_args(block_model.model_fields["template"].annotation)[0]
    if models.ROAD_TEMPLATES.get(name) is not block_model:
        raise ImportError(f"{block_model.__name__}: not a road schema of scenario/models.py")

    def register(fn):
        TEMPLATES[name] = fn
        return fn

    return register


def _lanes(block: models.TownRoad, n_driving: int, width: float) -> list[LaneSpec]:
    lanes = []
    if block.sidewalk:
        lanes.append(LaneSpec("sidewalk", SIDEWALK_WIDTH))
    if block.parking_lane:
        lanes.append(LaneSpec("parking", PARKING_WIDTH))
    if block.bike_lane:
        lanes.append(LaneSpec("bike", BIKE_WIDTH))
    lanes += [LaneSpec("driving", width) for _ in range(n_driving)]
    if block.left_parking_lane:  # a parking lane on the left of the ego's lanes
        lanes.append(LaneSpec("parking", PARKING_WIDTH))
    return lanes


def _polyline(total: float, bends, start=(0.0, 0.0), heading_deg: float = 0.0, step: float = 2.0) -> np.ndarray:
    """A road's reference line from `start`, heading `heading_deg`: straight, except for circular
    arcs `bends` = [(at_m, turn_deg, radius), ...] (left positive), laid in `step` m pieces."""
    heading, pos, s = np.deg2rad(heading_deg), np.asarray(start, dtype=float), 0.0
    arcs = [(at, at + abs(np.deg2rad(t)) * r, np.sign(t) / r) for at, t, r in bends if t and r > 0]
    pts = [pos.copy()]
    ends = sorted({e for lo, hi, _ in arcs for e in (lo, hi)})
    while s < total - 1e-9:
        ds = min([step, total - s] + [e - s for e in ends if e > s + 1e-9])  # arcs end exactly
        heading += sum(k * ds for lo, hi, k in arcs if lo <= s + 1e-9 < hi)
        pos = pos + ds * np.array([np.cos(heading), np.sin(heading)])
        s += ds
        pts.append(pos.copy())
    return np.array(pts)


def _bend_fitting(turn_deg: float, room: float, radius: float = 40.0, min_radius: float = 10.0) -> float:
    """The radius of a bend of `turn_deg` that fits in `room` m of road (tighter if it must be)."""
    theta = abs(np.deg2rad(turn_deg))
    return radius if theta * radius <= room else max(room / max(theta, 1e-6), min_radius)


@template(models.RoadTemplate)
def road_template(block: models.RoadTemplate, entry) -> RoadLayout:
    """A straight or bent road, N lanes the ego's way and M the other (M may be 0)."""
    width, n_fwd, n_back, speed = block.lane_width, block.lanes, block.opposite_lanes, block.speed_limit
    turn = float(entry.turn_deg) if block.curve == "route" else float(block.curve)
    length = float(entry.length_m)
    # `front_margin`: road beyond the route's end, where oncoming flows start; the TwoWays types
    # need it long, so that an oncoming car is seen as far ahead as the gap the ego has to judge
    total = BACK_MARGIN + length + block.front_margin
    radius = _bend_fitting(turn, 0.6 * length, block.curve_radius, 12.0)
    arc = abs(np.deg2rad(turn)) * radius
    bend_start = BACK_MARGIN + max(0.5 * (length - arc), 0.0)
    shape = _polyline(total, [(bend_start, turn, radius)])
    # The reference line is the road's centre: forward lanes lie to its right, opposite lanes to its left.
    fwd = EdgeSpec("road_fwd", "A", "B", shape, _lanes(block, n_fwd, width), speed, 2)
    edges = {fwd.id: fwd}
    if n_back > 0:
        back_block = block.model_copy(update={"parking_lane": block.opposite_parking_lane, "left_parking_lane": False})
        edges["road_back"] = EdgeSpec("road_back", "B", "A", shape[::-1].copy(), _lanes(back_block, n_back, width), speed, 2)
    nodes = [{"id": "A", "x": shape[0, 0], "y": shape[0, 1], "type": "dead_end"},
             {"id": "B", "x": shape[-1, 0], "y": shape[-1, 1], "type": "dead_end"}]
    lane_sel = block.ego_lane
    if isinstance(lane_sel, models.LaneChoice):  # chosen by a route parameter, e.g. {param: direction, right: 1, left: 0}
        choice = lane_sel
        by_value = {"left": choice.left, "right": choice.right, "opposite": choice.opposite}
        chosen = by_value.get(str(entry.params.get(choice.param, "")))
        lane_sel = chosen if chosen is not None else choice.default
    if lane_sel == "parking":
        ego_lane = next(i for i, lane in enumerate(fwd.lanes) if lane.kind == "parking")
    else:
        ego_lane = fwd.driving_index(int(lane_sel))
    legs, lane = [], ego_lane
    for change in block.lane_changes:  # [{after_m: 40, to: 1, length: 30}, ...] along the route
        legs.append(Leg("road_fwd", lane, until=BACK_MARGIN + change.after_m, change_length=change.length))
        lane = fwd.driving_index(change.to)
    legs.append(Leg("road_fwd", lane))
    traffic = [["road_fwd"]] + ([["road_back"]] if n_back > 0 else [])
    return RoadLayout("road", nodes, edges, [], legs, BACK_MARGIN, length,
                      traffic_edges=traffic, meta={"turn_deg": turn})


ARMS = {"N": (0.0, 1.0), "E": (1.0, 0.0), "S": (0.0, -1.0), "W": (-1.0, 0.0)}
ARM_ANGLE = {"E": 0.0, "N": 90.0, "W": 180.0, "S": 270.0}  # degrees, counter-clockwise from +x
LEFT_OF = {"S": "W", "W": "N", "N": "E", "E": "S"}  # arriving from S (heading north), a left turn exits W
RIGHT_OF = {v: k for k, v in LEFT_OF.items()}
OPPOSITE = {"N": "S", "S": "N", "E": "W", "W": "E"}
CONTROLS = {"traffic_light": "traffic_light", "priority": "priority", "allway_stop": "allway_stop",
            "priority_stop": "priority_stop", "right_before_left": "right_before_left"}
# The junction's turn takes the route's angle where a clean four-way junction can. An exit arm
# closer than 60 degrees to its neighbour makes one long, skewed junction area, and makes "straight
# on" ambiguous for the traffic that crosses it (two exits turning 45 degrees either way).
JUNCTION_TURN = {"left": (60.0, 120.0), "right": (-120.0, -60.0), "straight": (-30.0, 30.0)}


def turn_of(block: models.JunctionTemplate, entry) -> str:
    turn = block.ego_turn
    if turn == "route":
        t = float(entry.turn_deg)
        return "straight" if abs(t) < 30 else ("left" if t > 0 else "right")
    return str(turn)


def junction_roles(ego_from: str, ego_to: str) -> dict[str, str]:
    """Arms named from the ego's point of view, so that a scenario file says which approach its
    actors use whatever way the route turns (`exit_out`, `opposite_in`, ...): the compass arm of
    each role. `feeder`: the approach whose straight-on traffic ends in the
    ego's exit (EnterActorFlow's flow); when the ego goes straight, the approach on its right."""
    feeder = OPPOSITE[ego_to] if OPPOSITE[ego_to] != ego_from else RIGHT_OF[ego_from]
    return {"approach": ego_from, "exit": ego_to, "opposite": OPPOSITE[ego_from], "left": LEFT_OF[ego_from],
            "right": RIGHT_OF[ego_from], "feeder": feeder}


def resolve_edge(name: str, layout: RoadLayout) -> str:
    """`exit_out` -> `W_out` on a junction whose ego exits west; any other name as it is."""
    role, _, rest = name.partition("_")
    roles = layout.meta.get("roles", {})
    return f"{roles[role]}_{rest}" if role in roles and rest else name


def resolve_edges(names, layout: RoadLayout, key: str = "edges") -> list[str]:
    """A scenario's role-named edges as this layout's edges. On a template, one name each; on a
    CARLA town (scenario/towns.py) a role is a chain of the town's edges, and a light's `green_with`
    names the chain's edge at the junction."""
    chains = layout.meta.get("edge_roles")
    if chains is None:
        return [resolve_edge(str(e), layout) for e in names]
    if key == "green_with":
        return [chains[str(e)][-1] if str(e) in chains else str(e) for e in names]
    return [e for n in names for e in chains.get(str(n), [str(n)])]


def resolve_actors(actors: tuple[A, ...], layout: RoadLayout) -> tuple[A, ...]:
    """The scenario's actors (typed specs) with their role-named edges (`edges`, `green_with`) made
    this layout's edges. On a town, a flow's lane (the k-th driving lane from the right on a
    template) becomes each edge's own lane index."""
    out = []
    for a in actors:
        names: dict[str, object] = {key: resolve_edges(getattr(a, key), layout, key)
                                    for key in ("edges", "green_with") if getattr(a, key, None)}
        if "edges" in names and "edge_roles" in layout.meta and getattr(a, "lane", None) is not None:
            k = int(a.lanes[0] if getattr(a, "lanes", None) else a.lane)  # type: ignore[attr-defined]
            flow = layout.meta.get("flow") if isinstance(a, models.ActorFlowSpec) else None
            if flow:  # the route's own source and sink positions (upstream's start/end_actor_flow)
                names.update(edges=flow["edges"], lanes=flow["lanes"][min(k, len(flow["lanes"]) - 1)],
                             source_m=flow["source_m"])
            else:
                names["lanes"] = [layout.edges[e].driving_lanes[min(k, len(layout.edges[e].driving_lanes) - 1)]
                                  for e in resolve_edges(a.edges, layout)]  # type: ignore[attr-defined]
        out.append(a.model_copy(update=names) if names else a)
    return tuple(out)


@template(models.JunctionTemplate)
def junction_template(block: models.JunctionTemplate, entry) -> RoadLayout:
    """A four-way junction; the major road runs W-E (for priority control). The ego's exit arm
    leaves at the route's turn angle (kept within JUNCTION_TURN of its kind); what of the route's
    turn the junction cannot take is laid as bends of the approach and exit arms, half each, so the
    ego's heading changes over the route by the route's `turn_deg`."""
    control, width, n, speed = block.control, block.lane_width, block.lanes, block.speed_limit
    length = float(entry.length_m)
    # m from the route's start to the junction: a type's own (the Vanilla routes start 4-7 m before
    # it), or 0.45 of the route and at least 15 m
    approach = max(block.approach, 3.0) if block.approach is not None else max(0.45 * length, 15.0)
    arm = max(block.arm_length, approach + BACK_MARGIN, length - approach + FRONT_MARGIN, 80.0)
    ego_from = block.ego_approach or ("W" if block.ego_major else "S")
    turn = turn_of(block, entry)
    ego_to = {"left": LEFT_OF[ego_from], "right": RIGHT_OF[ego_from], "straight": OPPOSITE[ego_from]}[turn]
    arms = [a for a in ARMS if a in block.arms]
    for needed in (ego_from, ego_to):
        if needed not in arms:
            raise RoadError("arms", f"arms that include the ego's approach and exit ({ego_from}, {ego_to})", arms)
    nominal = {"left": 90.0, "right": -90.0, "straight": 0.0}[turn]
    route_turn = float(entry.turn_deg) if block.ego_turn == "route" or abs(entry.turn_deg) > 1 else nominal
    at_junction = float(np.clip(route_turn, *JUNCTION_TURN[turn]))
    rest = route_turn - at_junction
    heading_in = ARM_ANGLE[ego_from] + 180.0
    angle: dict[str, float] = {a: ARM_ANGLE[a] for a in arms}
    angle[ego_to] = heading_in + at_junction
    # outward bends (at m from the centre, turn, radius); the ego drives the approach inwards, so
    # its arm bends the other way
    bends: dict[str, list] = {a: [] for a in arms}
    if abs(rest) >= 1.0:
        d0 = 12.0
        bends[ego_from] = [(d0, -rest / 2, _bend_fitting(rest / 2, approach - d0 - 5.0))]
        bends[ego_to] = [(d0, rest / 2, _bend_fitting(rest / 2, length - approach - d0 - 5.0))]
    nodes = [{"id": "C", "x": 0.0, "y": 0.0, "type": CONTROLS[control]}]
    edges = {}
    for a in arms:
        # a straight arm is one segment: netconvert keeps its shape points, and 2 m pieces would
        # only make every lane's geometry longer to walk
        out = _polyline(arm, bends[a], heading_deg=angle[a], step=arm if not bends[a] else 2.0)
        far = out[-1]
        nodes.append({"id": a, "x": far[0], "y": far[1], "type": "dead_end"})
        prio = 2 if a in ("W", "E") else 1
        edges[f"{a}_in"] = EdgeSpec(f"{a}_in", a, "C", out[::-1].copy(), _lanes(block, n, width), speed, prio)
        edges[f"{a}_out"] = EdgeSpec(f"{a}_out", "C", a, out, _lanes(block, n, width), speed, prio)
    first = edges[f"{ego_from}_in"]
    drv = first.driving_lanes
    ego_lane = drv[-1] if turn == "left" else drv[0]
    exit_lane = edges[f"{ego_to}_out"].driving_lanes[0 if turn != "left" else -1]
    legs = [Leg(f"{ego_from}_in", ego_lane), Leg(f"{ego_to}_out", exit_lane)]
    # route starts `approach` m before the junction; the in-edge's lane is shortened by netconvert, so
    # the builder places the start relative to the lane end (negative = from the end)
    traffic = [[f"{a}_in", f"{b}_out"] for a in arms for b in arms if a != b]
    return RoadLayout("junction", nodes, edges, [], legs, -approach, length, junction="C", traffic_edges=traffic,
                      meta={"turn": turn, "ego_from": ego_from, "ego_to": ego_to, "control": control,
                            "turn_deg": route_turn, "junction_turn_deg": at_junction,
                            "roles": {k: v for k, v in junction_roles(ego_from, ego_to).items() if v in arms}})


MERGE_STEP = 35.0  # m between a ramp start's lane changes across the motorway


@template(models.HighwayTemplate)
def highway_template(block: models.HighwayTemplate, entry) -> RoadLayout:
    """A motorway with an on-ramp: main_in (N lanes) -> weave (N+1, lane 0 an acceleration lane that
    ends) -> main_out (N). The ego starts on the ramp unless `ego_on: main`."""
    width, n, speed, ramp_speed = block.lane_width, block.lanes, block.speed_limit, block.ramp_speed_limit
    length = float(entry.length_m)
    weave = block.weave_length
    ramp_len = block.ramp_length if block.ramp_length is not None else max(0.35 * length, 40.0)
    main_len = ramp_len + BACK_MARGIN
    out_len = max(length - ramp_len - weave, 0.0) + FRONT_MARGIN + 40.0
    angle_deg = block.ramp_angle_deg
    # "route": the ramp meets the motorway at the route's turn, so that the ego ends parallel to it
    angle = np.deg2rad(float(np.clip(-float(entry.turn_deg), 3.0, 70.0)) if angle_deg == "route" else float(angle_deg))
    # The ramp's shape (its lane's left edge) meets the weave's lane 0 and runs parallel to the
    # motorway for its last 15 m, so netconvert needs no odd junction shape.
    lateral = n * width
    run = ramp_len + BACK_MARGIN
    ramp_shape = np.array([
        [-15.0 - run * np.cos(angle), -lateral - run * np.sin(angle)], [-15.0, -lateral], [0.0, -lateral]])
    # The route's turn is laid as one bend of the weave, after the merge has begun: the ego's
    # heading changes by -ramp angle on the ramp (or 0 on the motorway), the bend does the rest.
    on_ramp = block.ego_on == "ramp"
    bend = float(entry.turn_deg) + (np.rad2deg(angle) if on_ramp else 0.0)
    room = min(weave, length - (ramp_len if on_ramp else 0.0)) - 15.0
    weave_shape = _polyline(weave, [(10.0, bend, _bend_fitting(bend, room))] if abs(bend) >= 1.0 else [])
    tip = weave_shape[-1]
    d = weave_shape[-1] - weave_shape[-2]
    out_shape = tip + np.outer([0.0, out_len], d / np.hypot(*d))
    nodes = [
        {"id": "H0", "x": -main_len, "y": 0.0, "type": "priority"},
        {"id": "M1", "x": 0.0, "y": 0.0, "type": "priority"},
        {"id": "M2", "x": tip[0], "y": tip[1], "type": "priority"},
        {"id": "H3", "x": out_shape[-1, 0], "y": out_shape[-1, 1], "type": "dead_end"},
        {"id": "R0", "x": ramp_shape[0, 0], "y": ramp_shape[0, 1], "type": "dead_end"},
    ]
    main = lambda k: [LaneSpec("driving", width) for _ in range(k)]  # noqa: E731
    edges = {
        "main_in": EdgeSpec("main_in", "H0", "M1", np.array([[-main_len, 0.0], [0.0, 0.0]]), main(n), speed, 3),
        "weave": EdgeSpec("weave", "M1", "M2", weave_shape, main(n + 1), speed, 3),
        "main_out": EdgeSpec("main_out", "M2", "H3", out_shape, main(n), speed, 3),
        "ramp": EdgeSpec("ramp", "R0", "M1", ramp_shape, main(1), ramp_speed, 1),
    }
    conns = [{"from": "main_in", "to": "weave", "fromLane": i, "toLane": i + 1} for i in range(n)]
    conns += [{"from": "ramp", "to": "weave", "fromLane": 0, "toLane": 0}]
    conns += [{"from": "weave", "to": "main_out", "fromLane": i + 1, "toLane": i} for i in range(n)]
    change_at = block.merge_at if block.merge_at is not None else 0.45 * weave
    # The ego starts ramp_len m before the merge: on the ramp, or on the motorway beside it.
    if on_ramp:
        # onto the motorway's lane 0, then one lane at a time every MERGE_STEP m up to `ego_end_lane`
        end = block.ego_end_lane
        legs = [Leg("ramp", 0), Leg("weave", 0, until=change_at)]
        legs += [Leg("weave", k, until=change_at + k * MERGE_STEP) for k in range(1, end + 1)]
        legs += [Leg("weave", end + 1), Leg("main_out", end)]
    else:
        k = block.ego_lane
        legs = [Leg("main_in", k), Leg("weave", k + 1), Leg("main_out", k)]
    start = -ramp_len
    traffic = [["main_in", "weave", "main_out"], ["ramp", "weave", "main_out"]]
    return RoadLayout("highway", nodes, edges, conns, legs, start, length, traffic_edges=traffic,
                      meta={"weave_length": weave, "lanes": n})


@template(models.HighwayExitTemplate)
def highway_exit_template(block: models.HighwayExitTemplate, entry) -> RoadLayout:
    """A motorway with an off-ramp: main_in (N lanes) -> X, where lane 0 may leave onto `exit` and
    main_out continues with N lanes. The ego starts on lane `ego_lane` and must reach lane 0 before
    the exit (lane changes at `lane_changes`)."""
    width, n, speed = block.lane_width, block.lanes, block.speed_limit
    length = float(entry.length_m)
    approach = block.approach if block.approach is not None else max(0.6 * length, 50.0)
    main_len = approach + BACK_MARGIN
    angle = np.deg2rad(block.exit_angle_deg)
    exit_len = max(length - approach, 20.0) + FRONT_MARGIN
    lateral = n * width  # the exit's shape starts at the right edge of the motorway
    # The route's turn: a bend to the right is the exit's own, after it has left the motorway; a
    # bend to the left is the motorway's, before the exit (an exit that curves left would cross it).
    bend = float(entry.turn_deg) + np.rad2deg(angle)
    # an exit ramp's bend as wide as it may be and still come within 10 degrees of the route's turn
    # by the route's end: a tighter one would slow the ego down in the flow's lane before the exit
    room = length - approach - 22.0
    radius = max(_bend_fitting(bend, room, min_radius=20.0), room / max(np.deg2rad(abs(bend) - 10.0), 1e-6))
    exit_bends = [(2.0, bend, min(radius, 60.0))] if bend <= -1.0 else []
    main_bends = [(10.0, -bend, _bend_fitting(bend, approach - 15.0))] if bend >= 1.0 else []
    exit_shape = np.vstack([[0.0, -lateral], _polyline(exit_len, exit_bends, (15.0, -lateral), -np.rad2deg(angle))])
    main_shape = _polyline(main_len, main_bends, heading_deg=180.0)[::-1].copy()  # laid from X backwards
    out_len = exit_len + 40.0
    nodes = [
        {"id": "H0", "x": main_shape[0, 0], "y": main_shape[0, 1], "type": "dead_end"},
        {"id": "X", "x": 0.0, "y": 0.0, "type": "priority"},
        {"id": "H1", "x": out_len, "y": 0.0, "type": "dead_end"},
        {"id": "E1", "x": exit_shape[-1, 0], "y": exit_shape[-1, 1], "type": "dead_end"},
    ]
    main = lambda k: [LaneSpec("driving", width) for _ in range(k)]  # noqa: E731
    edges = {
        "main_in": EdgeSpec("main_in", "H0", "X", main_shape, main(n), speed, 3),
        "main_out": EdgeSpec("main_out", "X", "H1", np.array([[0.0, 0.0], [out_len, 0.0]]), main(n), speed, 3),
        "exit": EdgeSpec("exit", "X", "E1", exit_shape, main(1), block.exit_speed_limit, 1),
    }
    conns = [{"from": "main_in", "to": "main_out", "fromLane": i, "toLane": i} for i in range(n)]
    conns += [{"from": "main_in", "to": "exit", "fromLane": 0, "toLane": 0}]
    lane = block.ego_lane
    legs = []
    for change in block.lane_changes:
        legs.append(Leg("main_in", lane, until=main_len - approach + change.after_m))
        lane = change.to
    legs += [Leg("main_in", lane), Leg("exit", 0)]
    traffic = [["main_in", "main_out"], ["main_in", "exit"]]
    return RoadLayout("highway_exit", nodes, edges, conns, legs, -approach, length, traffic_edges=traffic,
                      meta={"lanes": n})


if set(TEMPLATES) != set(models.ROAD_TEMPLATES):  # a schema with no template, or a template with no schema
    raise ImportError(f"road templates {sorted(TEMPLATES)} against schemas {sorted(models.ROAD_TEMPLATES)}")


def build_layout(spec, entry) -> RoadLayout:
    """The road a scenario file's `road` block lays out for a route entry."""
    if entry.roads == "carla":
        from caad_sim.scenario.towns import town_layout

        return town_layout(spec, entry)
    try:
        return TEMPLATES[spec.road.template](spec.road, entry)
    except RoadError as e:
        raise SpecError(spec.path, f"road.{e.field}", e.expected, e.got) from None
