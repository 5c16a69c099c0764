"""The second road source: a route laid on its CARLA town's own roads (`--roads carla`).

The town's OpenDRIVE file (shipped in maps/carla, with its NOTICE) is converted once with
netconvert, as CARLA's own SUMO co-simulation converts it, and cached. The route's lanes come from
its Bench2Drive waypoints (maps/carla/routes.json.gz, CARLA's frame: CARLA -> SUMO is
(x + off_x, -y + off_y) with the net's offset). The result is a RoadLayout like a template's, with
the converted net in `net_file` and the scenario's role-named edges (`exit_out`, `opposite_in`,
`road_back`, ...) resolved on the real junction and road, so that the same scenario files and
actors play on it."""

from __future__ import annotations

import functools
import gzip
import json
import math
from typing import Any

import numpy as np

from caad_sim.core.errors import SpecError
from caad_sim.geometry.polyline import Polyline
from caad_sim.paths import data_dir
from caad_sim.scenario.netcache import converted, lane_kind, read_net
from caad_sim.scenario.roads import EdgeSpec, LaneSpec, Leg, RoadLayout

PUBLIC_TOWNS = ("Town01", "Town02", "Town03", "Town04", "Town05", "Town06", "Town07", "Town10HD")
ROAD_SOURCES = ("template", "carla")
# CARLA's own conversion (its Co-Simulation/Sumo netconvert recipe), plus what the templates' nets
# share: no U-turns, and CARLA's light groups (one approach green at a time, 10 s, 3 s, 2 s)
TOWN_OPTIONS = (
    "--geometry.min-radius.fix", "true", "--geometry.remove", "true", "--opendrive.curve-resolution", "1",
    "--opendrive.import-all-lanes", "true", "--output.original-names", "true", "--no-turnarounds", "true",
    "--tls.layout", "incoming", "--tls.green.time", "10", "--tls.yellow.time", "3", "--tls.allred.time", "2",
    "--no-warnings", "true",
)
# What each OpenDRIVE lane type becomes (netconvert's --type-files): the road's lanes allow what
# they allow in CARLA, and caad-sim's obstacles (custom1: a crashed car stands in a driving lane);
# a parking lane holds parked cars only, as a template's parking lane does; shoulders, borders and medians are not lanes of SUMO's at all
# (SUMO's own OpenDRIVE typemap discards them too), so no driver is ever put on one.
VEHICLES = "passenger truck trailer bus coach delivery motorcycle moped bicycle emergency authority evehicle taxi custom1"
TOWN_TYPEMAP = f"""<types>
  <type id="driving" priority="1" speed="13.89" width="3.5" allow="{VEHICLES}"/>
  <type id="bidirectional" priority="1" speed="13.89" width="3.5" allow="{VEHICLES}"/>
  <type id="entry" priority="1" speed="22.22" width="3.5" allow="{VEHICLES}"/>
  <type id="exit" priority="1" speed="22.22" width="3.5" allow="{VEHICLES}"/>
  <type id="onRamp" priority="1" speed="22.22" width="3.5" allow="{VEHICLES}"/>
  <type id="offRamp" priority="1" speed="22.22" width="3.5" allow="{VEHICLES}"/>
  <type id="parking" priority="1" speed="1.39" width="2.5" allow="custom1"/>
  <type id="sidewalk" priority="-2" speed="2.78" width="2.0" allow="pedestrian"/>
  <type id="biking" priority="-1" speed="5.56" width="1.5" allow="bicycle"/>
  <type id="shoulder" priority="0" speed="1.39" width="1.0" disallow="all" discard="true"/>
  <type id="border" priority="0" speed="1.39" width="0.1" disallow="all" discard="true"/>
  <type id="median" priority="0" speed="1.39" width="0.1" disallow="all" discard="true"/>
  <type id="none" priority="0" speed="1.39" width="1.0" disallow="all" discard="true"/>
  <type id="restricted" priority="0" speed="13.89" width="3.5" disallow="all" discard="true"/>
</types>
"""
MATCH_RADIUS = 2.0  # m: a waypoint lies on a lane whose centre line is this close, heading its way
MATCH_HEADING = math.radians(40.0)
FLOW_RADIUS = 5.0  # m: a flow's source or sink position names the driving lane this close
CHAIN_M = 80.0  # m of road a flow's role-named approach or exit is extended to (a template's arm is >= 80 m)
ARM_SECTOR = 50.0  # degrees either side of straight ahead, left, right or behind that name an arm


def town_map_path(town: str):
    return data_dir("maps") / "carla" / f"{town}.xodr.gz"


def town_net(town: str, lights: tuple[str, ...] = ()) -> str:
    """The town's SUMO network, converted on first use and kept in the network cache; with
    `lights`, the junctions (node ids) given a traffic light of netconvert's (--tls.set)."""
    data = gzip.decompress(town_map_path(town).read_bytes())
    options = TOWN_OPTIONS + (("--tls.set", ",".join(lights)) if lights else ())
    out = converted(town, {"xodr": data, "typ.xml": TOWN_TYPEMAP.encode()}, options,
                    lambda p: ["--opendrive", str(p["xodr"]), "--type-files", str(p["typ.xml"])], f"CARLA's {town}")
    return str(out)


def read_town(town: str):
    """The town's net as sumolib reads it (internal lanes included), once per process and town."""
    return read_net(town_net(town))


@functools.lru_cache(maxsize=1)
def route_geometries() -> dict[str, dict]:
    """Route id -> its waypoints, trigger and scenario parameters in CARLA's frame."""
    doc = json.loads(gzip.decompress((data_dir("maps") / "carla" / "routes.json.gz").read_bytes()))
    return doc["routes"]


def check_town_route(entry, where: str) -> None:
    """A route `--roads carla` can lay: its town has a public map and caad-sim has its waypoints.
    Refused with one line otherwise (bad input, exit 2)."""
    if entry.town not in PUBLIC_TOWNS:
        raise SpecError(entry.source, f"{where}.town", f"a town with a public map for --roads carla "
                        f"({', '.join(PUBLIC_TOWNS)}); route {entry.id} runs on templates only "
                        "(try --routes bench220-towns)", entry.town)
    geo = route_geometries().get(entry.id)
    if geo is None or geo["town"] != entry.town:
        raise SpecError(entry.source, f"{where}.id", f"a Bench2Drive route laid in {entry.town} (caad-sim has the "
                        "waypoints of the 55 routes in bench220-towns)", entry.id)


def carla_to_sumo(net, xy) -> np.ndarray:
    """CARLA's left-handed (x, y) -> the net's frame."""
    ox, oy = net.getLocationOffset()
    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    return np.c_[xy[:, 0] + ox, -xy[:, 1] + oy]


def _heading_at(lane, pos: float) -> float:
    from sumolib.geomhelper import positionAtShapeOffset

    shape, length = lane.getShape(), lane.getLength()
    a = positionAtShapeOffset(shape, max(pos - 1.0, 0.0))
    b = positionAtShapeOffset(shape, min(pos + 1.0, length))
    return math.atan2(b[1] - a[1], b[0] - a[0])


def driving(lane) -> bool:
    return lane.allows("passenger") and not lane.getEdge().getID().startswith(":")


@functools.lru_cache(maxsize=8)
def _driving_lanes(town: str, internal: bool = False) -> tuple[list, np.ndarray]:
    """The town's driving lanes (with `internal`, its junctions' too) and each one's bounding box (N, 4)."""
    net = read_town(town)
    lanes = [ln for e in net.getEdges(withInternal=internal) for ln in e.getLanes()
             if ln.allows("passenger") and len(ln.getShape()) >= 2]
    boxes = np.array([[*np.min(ln.getShape(), axis=0), *np.max(ln.getShape(), axis=0)] for ln in lanes])
    return lanes, boxes


def match_lanes(town: str, points: np.ndarray) -> list[tuple[Any, float] | None]:
    """For each point (the net's frame), the driving lane it lies on and its position along it
    (None inside a junction, or off every lane heading the route's way): the nearest lane within
    MATCH_RADIUS whose heading there is within MATCH_HEADING of the route's."""
    lanes, boxes = _driving_lanes(town)
    lo, hi = points.min(axis=0) - MATCH_RADIUS, points.max(axis=0) + MATCH_RADIUS
    near = np.flatnonzero((boxes[:, 0] <= hi[0]) & (boxes[:, 2] >= lo[0]) & (boxes[:, 1] <= hi[1]) & (boxes[:, 3] >= lo[1]))
    headings = np.arctan2(np.diff(points[:, 1]), np.diff(points[:, 0]))
    headings = np.r_[headings, headings[-1:]]
    best_d = np.full(len(points), np.inf)
    best: list[tuple[Any, float] | None] = [None] * len(points)
    for i in near:  # a route's few dozen lanes, each against all its points at once
        line = Polyline(np.array(lanes[i].getShape(), dtype=float))
        pos, _ = line.project(points)
        at, lane_heading = line.interpolate(pos)
        dist = np.hypot(*(at - points).T)  # to the lane's nearest point: a point past its end is off it
        dh = np.abs((lane_heading - headings + np.pi) % (2 * np.pi) - np.pi)
        ok = (dist <= MATCH_RADIUS) & (dh < MATCH_HEADING) & (dist < best_d)
        for k in np.flatnonzero(ok):
            best_d[k], best[k] = dist[k], (lanes[i], float(pos[k]))
    return best


def _connection(a, b):
    """The lane-level connections from edge a to edge b."""
    return list(a.getOutgoing().get(b, []))


def ego_legs(net, matched: list) -> list[Leg]:
    """The ego's legs along the matched lanes: a lane change where consecutive waypoints change lane
    on one edge, and the connection between edges nearest the lanes the waypoints name."""
    seq: list[tuple[Any, float]] = [m for m in matched if m is not None]
    if not seq:
        raise ValueError("no waypoint of the route lies on a driving lane")
    legs: list[Leg] = []
    lane, _ = seq[0]
    for nxt, pos in seq[1:]:
        if nxt.getEdge() is lane.getEdge():
            if nxt is not lane:
                legs.append(Leg(lane.getEdge().getID(), lane.getIndex(), until=max(pos - 15.0, 0.0), change_length=15.0))
                lane = nxt
            continue
        conns = _connection(lane.getEdge(), nxt.getEdge())
        if not conns:  # an edge between them no waypoint fell on: the shortest way through
            path, _ = net.getShortestPath(lane.getEdge(), nxt.getEdge())
            if not path:
                raise ValueError(f"no way from edge {lane.getEdge().getID()} to {nxt.getEdge().getID()} on the net")
            for mid in path[1:-1]:
                legs.append(Leg(lane.getEdge().getID(), lane.getIndex()))
                lane = min((ln for ln in mid.getLanes() if driving(ln)), key=lambda ln: abs(ln.getIndex() - lane.getIndex()))
            conns = _connection(lane.getEdge(), nxt.getEdge())
        c = min(conns, key=lambda c: (abs(c.getFromLane().getIndex() - lane.getIndex())
                                      + abs(c.getToLane().getIndex() - nxt.getIndex())))
        if c.getFromLane() is not lane:  # the turn is taken from another lane of this edge
            legs.append(Leg(lane.getEdge().getID(), lane.getIndex(), until=max(lane.getLength() - 25.0, 0.0),
                            change_length=15.0))
        legs.append(Leg(c.getFromLane().getEdge().getID(), c.getFromLane().getIndex()))
        lane = c.getToLane()
        if lane is not nxt:
            legs.append(Leg(lane.getEdge().getID(), lane.getIndex(), until=min(pos + 5.0, lane.getLength() - 16.0),
                            change_length=15.0))
            lane = nxt
    legs.append(Leg(lane.getEdge().getID(), lane.getIndex()))
    return _merged(legs)


def route_length(points: np.ndarray, matched: list) -> float:
    """The route's length on the road, from its first waypoint on a lane to its last: along the
    lane between two waypoints on the same lane (a waypoint beside the centre line does not add
    road the legs do not have), straight between the others."""
    on = [(p, m) for p, m in zip(points, matched) if m is not None]
    total = 0.0
    for (p, (lane, pos)), (q, (lane2, pos2)) in zip(on, on[1:]):
        total += abs(pos2 - pos) if lane2 is lane else float(np.hypot(*(q - p)))
    return max(total - 0.5, 1.0)


def _merged(legs: list[Leg]) -> list[Leg]:
    """Consecutive legs on one lane of one edge made one (the last one's `until`)."""
    out: list[Leg] = []
    for leg in legs:
        if out and out[-1].edge == leg.edge and out[-1].lane == leg.lane:
            out[-1] = leg
        else:
            out.append(leg)
    return out


def _edge_spec(edge) -> EdgeSpec:
    lanes = [LaneSpec(lane_kind(ln), float(ln.getWidth())) for ln in edge.getLanes()]
    shape = np.array(edge.getShape(), dtype=float)
    return EdgeSpec(edge.getID(), edge.getFromNode().getID(), edge.getToNode().getID(), shape, lanes,
                    float(edge.getSpeed()), int(edge.getPriority()))


def _bearing(edge, at_end: bool, node) -> float:
    """Direction (radians) from the junction's centre to the edge's far part: its arm."""
    shape = np.array(edge.getShape(), dtype=float)
    cx, cy = node.getCoord()
    far = shape[0] if at_end else shape[-1]  # an incoming edge's far end is its start
    return math.atan2(far[1] - cy, far[0] - cx)


def _straight_on(edge, incoming: bool):
    """The edge that continues `edge` straight on away from the junction (upstream of an incoming
    one, downstream of an outgoing one), or None."""
    if incoming:
        cands = [e for e in edge.getFromNode().getIncoming() if edge in e.getOutgoing()]
        cands = [e for e in cands if any(c.getDirection() == "s" for c in e.getOutgoing()[edge])]
    else:
        cands = [e for e, conns in edge.getOutgoing().items() if any(c.getDirection() == "s" for c in conns)]
    cands = [e for e in cands if not e.getID().startswith(":") and any(driving(ln) for ln in e.getLanes())]
    return cands[0] if len(cands) == 1 else None


def chain(edge, incoming: bool, metres: float = CHAIN_M) -> list[str]:
    """The edge with the road that continues it straight on, until `metres` of road: an approach
    from far enough upstream for a flow to start there, or an exit long enough to leave by."""
    edges, total = [edge], edge.getLength()
    while total < metres:
        nxt = _straight_on(edges[-1], incoming)
        if nxt is None or nxt in edges:
            break
        edges.append(nxt)
        total += nxt.getLength()
    ids = [e.getID() for e in edges]
    return ids[::-1] if incoming else ids


def junction_roles(net, node, approach, exit_edge) -> dict[str, list[str]]:
    """The real junction's arms named from the ego's point of view, as the templates name them
    (`approach`, `exit`, `opposite`, `left`, `right`, `feeder`; each with `_in` and `_out`), as
    edge chains. Each arm's far end is measured against the ego's heading as it arrives (behind it,
    ahead, left, right), and the names are given nearest first, each once, within ARM_SECTOR
    degrees: a skewed junction's arm 45 degrees off goes to whichever side is still free."""
    lane = next(ln for ln in approach.getLanes() if driving(ln))
    heading = _heading_at(lane, lane.getLength() - 0.5)
    sector = {"approach": 180.0, "opposite": 0.0, "left": 90.0, "right": -90.0}

    def off(edge, incoming: bool, centre: float) -> float:
        rel = math.degrees((_bearing(edge, incoming, node) - heading + math.pi) % (2 * math.pi) - math.pi)
        return abs((rel - centre + 180.0) % 360.0 - 180.0)

    roles: dict[str, list[str]] = {"approach_in": chain(approach, True), "exit_out": chain(exit_edge, False)}
    ego_edges = {approach.getID(), exit_edge.getID()}
    for incoming, suffix in ((True, "_in"), (False, "_out")):
        arms = [e for e in (node.getIncoming() if incoming else node.getOutgoing())
                if not e.getID().startswith(":") and e.getID() not in ego_edges and any(driving(ln) for ln in e.getLanes())]
        pairs = sorted((off(e, incoming, c), e.getID(), name) for e in arms for name, c in sector.items())
        taken: set[str] = set()
        for dist, eid, name in pairs:
            if dist <= ARM_SECTOR and eid not in taken and f"{name}{suffix}" not in roles \
                    and not (incoming and name == "approach"):
                roles[f"{name}{suffix}"] = chain(net.getEdge(eid), incoming)
                taken.add(eid)
    exit_arm = min(sector, key=lambda name: off(exit_edge, False, sector[name]))
    # the approach whose straight-on traffic ends in the ego's exit; when the ego goes straight on, its right
    feeder = {"left": "right", "right": "left", "opposite": "right"}.get(exit_arm, "")
    if feeder and f"{feeder}_in" in roles:
        roles["feeder_in"] = roles[f"{feeder}_in"]
    return roles


def _nearest_driving(town: str, xy, radius: float = FLOW_RADIUS):
    """(lane, position) of the driving lane nearest a point, whatever its heading, or None beyond
    `radius`."""
    lanes, boxes = _driving_lanes(town, internal=True)
    x, y = float(xy[0]), float(xy[1])
    near = np.flatnonzero((boxes[:, 0] - radius <= x) & (boxes[:, 2] + radius >= x)
                          & (boxes[:, 1] - radius <= y) & (boxes[:, 3] + radius >= y))
    best = None
    for i in near:
        line = Polyline(np.array(lanes[i].getShape(), dtype=float))
        pos, _ = line.project(np.array([[x, y]]))
        dist = float(np.hypot(*(line.interpolate(pos)[0][0] - (x, y))))
        if dist <= radius and (best is None or dist < best[2]):
            best = (lanes[i], float(pos[0]), dist)
    return best[:2] if best else None


def _off_junction(match):
    """A (lane, position) on a junction's internal lane as the start of the lane it leads to."""
    lane, pos = match
    while lane.getEdge().getID().startswith(":") and lane.getOutgoing():
        lane, pos = lane.getOutgoing()[0].getToLane(), 0.0
    return lane, pos


def _follow(lane, edges: list) -> list[int]:
    """Lane indices along `edges` from `lane` on the first: at each edge the lane a connection
    reaches (straight on first), else the driving lane of the nearest index."""
    out, cur = [lane.getIndex()], lane
    for edge in edges[1:]:
        conns = [c for c in cur.getOutgoing() if c.getToLane().getEdge() is edge]
        if conns:
            cur = sorted(conns, key=lambda c: c.getDirection() != "s")[0].getToLane()
        else:
            cur = min((ln for ln in edge.getLanes() if driving(ln)), key=lambda ln: abs(ln.getIndex() - cur.getIndex()))
        out.append(cur.getIndex())
    return out


def positioned_flow(net, town: str, params: dict) -> dict | None:
    """A flow between the route's start_actor_flow and end_actor_flow positions (upstream's
    ActorFlow sources and sinks): the edges between them, for each lane k (k-th driving lane from
    the right at the source) the lane on every edge, and where on the first edge it starts."""
    if not {"start_actor_flow", "end_actor_flow"} <= set(params):
        return None
    src, dst = (carla_to_sumo(net, [float(params[k]["x"]), float(params[k]["y"])])[0]
                for k in ("start_actor_flow", "end_actor_flow"))
    a, b = _nearest_driving(town, src), _nearest_driving(town, dst)
    if a is None or b is None:
        return None
    # a source or sink inside a junction (upstream puts some there): the road that leaves it
    a, b = (_off_junction(m) for m in (a, b))
    path, _ = net.getShortestPath(a[0].getEdge(), b[0].getEdge())
    if not path:
        return None
    path = [e for e in path if not e.getID().startswith(":")]
    first = [ln for ln in path[0].getLanes() if driving(ln)]
    lanes = [_follow(ln, path) for ln in first]
    return {"edges": [e.getID() for e in path], "lanes": lanes, "source_m": a[1],
            "source_xy": [float(src[0]), float(src[1])]}


def _out_of_parking(net, spec, entry, legs: list[Leg], start: float) -> list[Leg]:
    """A type whose ego starts parked (the road block's `ego_lane: parking`, ParkingExit) starts in
    the parking lane beside the route's first lane, on the side of its `direction`, and pulls out
    as the block's first lane change says (upstream moves the ego into the parking spot)."""
    if getattr(spec.road, "ego_lane", None) != "parking":
        return legs
    edge = net.getEdge(legs[0].edge)
    step = 1 if str(entry.params.get("direction", "right")) == "left" else -1
    k = legs[0].lane + step
    kinds = edge.getType().split("|")
    if not (0 <= k < len(kinds)) or kinds[k] != "parking":
        return legs  # no parking lane there: the ego starts on the route's lane
    change = spec.road.lane_changes[0] if spec.road.lane_changes else None
    pull = Leg(legs[0].edge, k, until=start + (change.after_m if change else 0.0),
               change_length=change.length if change else 9.0)
    return [pull, *legs]


def _reverse(net, edge):
    """The edge of the same road the other way (CARLA's road id with the sign flipped), or None."""
    for cand in edge.getToNode().getOutgoing():
        if cand.getToNode() is edge.getFromNode() and not cand.getID().startswith(":"):
            return cand
    return None


def town_layout(spec, entry) -> RoadLayout:
    """The route laid on its town's net: the ego's legs from its waypoints, the junction it is
    about, the role-named edges of the scenario file, and the background traffic's edge routes."""
    geo = route_geometries()[entry.id]
    net = read_town(entry.town)
    pts = carla_to_sumo(net, geo["wps"])
    try:
        matched = match_lanes(entry.town, pts)
        legs = ego_legs(net, matched)
    except ValueError as err:
        raise SpecError(entry.source, "roads", f"a route caad-sim can lay on {entry.town}'s roads ({err})",
                        entry.id) from None
    first = next(m for m in matched if m is not None)
    start = float(first[1])
    length = route_length(pts, matched)
    legs = _out_of_parking(net, spec, entry, legs, start)
    ego_edges = [leg.edge for i, leg in enumerate(legs) if i == 0 or legs[i - 1].edge != leg.edge]
    edges = {e: _edge_spec(net.getEdge(e)) for e in ego_edges}
    # the junction the route crosses (the first one, where its edges change); its roles
    roles: dict[str, list[str]] = {}
    junction = ""
    for a, b in zip(ego_edges, ego_edges[1:]):
        node = net.getEdge(a).getToNode()
        if len(node.getIncoming()) + len(node.getOutgoing()) > 4 or node.getType() == "traffic_light":
            junction = node.getID()
            roles = junction_roles(net, node, net.getEdge(a), net.getEdge(b))
            break
    # the road the other way along the ego's edges (the TwoWays types' oncoming flows)
    back = [r.getID() for r in (_reverse(net, net.getEdge(e)) for e in reversed(ego_edges)) if r is not None]
    roles["road_fwd"] = ego_edges
    if back:
        roles["road_back"] = back
    for names in roles.values():
        for e in names:
            edges.setdefault(e, _edge_spec(net.getEdge(e)))
    traffic = [list(ego_edges)] + ([back] if back else [])
    if junction:
        ins = [k for k in roles if k.endswith("_in")]
        outs = [k for k in roles if k.endswith("_out")]
        traffic = [roles[i] + roles[o] for i in ins for o in outs
                   if net.getEdge(roles[o][0]) in net.getEdge(roles[i][-1]).getOutgoing()]
        traffic = [t for t in traffic if len(set(t)) == len(t)]
    nodes = []
    if junction:
        cx, cy = net.getNode(junction).getCoord()
        nodes = [{"id": junction, "x": float(cx), "y": float(cy), "type": net.getNode(junction).getType()}]
    flow = positioned_flow(net, entry.town, geo["params"])
    for e in (flow or {}).get("edges", []):
        edges.setdefault(e, _edge_spec(net.getEdge(e)))
    trigger = carla_to_sumo(net, geo["trigger"][:2])[0]
    # a light the scenario needs where the town has none (the 2019 Town03 and Town05 files carry no
    # signals, and a few junctions of the others none): netconvert sets one there, as CARLA has
    lights: tuple[str, ...] = ()
    if junction and getattr(spec.road, "control", "") == "traffic_light" and nodes[0]["type"] != "traffic_light":
        lights = (junction,)
        nodes[0]["type"] = "traffic_light"
    return RoadLayout("carla", nodes, edges, [], legs, start, length, junction=junction, traffic_edges=traffic,
                      meta={"turn_deg": float(entry.turn_deg), "town": entry.town, "edge_roles": roles,
                            "trigger_xy": [float(trigger[0]), float(trigger[1])], "flow": flow, "lights": list(lights)},
                      net_file=town_net(entry.town, lights))
