"""A SUMO network (read with sumolib) -> MapData, and the ego's legs -> Route."""

from __future__ import annotations

import numpy as np
import shapely
from shapely.geometry import LineString, Polygon

from caad_sim.core.types import COMMAND_INDEX, Lane, LaneLink, MapData, Route, StopLine
from caad_sim.geometry.polyline import Polyline, polyline_headings, resample_polyline
from caad_sim.scenario.netcache import lane_kind
from caad_sim.scenario.roads import RoadLayout

LINK_PRIORITY = {"M": "major", "m": "minor", "s": "stop", "w": "allway_stop", "=": "right_before_left",
                 "o": "signal", "O": "signal"}
TURN_COMMAND = {"l": "left", "L": "left", "r": "right", "R": "right", "s": "straight", "t": "left"}
COMMAND_LEAD_IN = 10.0  # m before a junction where the turn command already applies
TARGET_SPACING = 50.0  # m between sparse target points


def via_chain(net, conn) -> tuple[str, ...]:
    """The internal lanes a connection drives through, in order (left turns may have two)."""
    chain = []
    via = conn.getViaLaneID()
    while via:
        chain.append(via)
        outgoing = net.getLane(via).getOutgoing()
        via = outgoing[0].getViaLaneID() if outgoing else ""
    return tuple(chain)


def build_map(net) -> MapData:
    lanes: dict[str, Lane] = {}
    for edge in net.getEdges(withInternal=True):
        for lane in edge.getLanes():
            shape = np.array(lane.getShape(), dtype=float)
            if len(shape) < 2 or Polyline(shape).length < 1e-3:
                continue
            kind = lane_kind(lane)
            idx = lane.getIndex()
            neighbours = {}
            for side, j in (("left", idx + 1), ("right", idx - 1)):
                if 0 <= j < len(edge.getLanes()) and lane_kind(edge.getLanes()[j]) == kind == "driving":
                    neighbours[side] = edge.getLanes()[j].getID()
            lanes[lane.getID()] = Lane(
                id=lane.getID(), road_id=edge.getID(), index=idx, centreline=shape, width=float(lane.getWidth()),
                kind=kind, in_junction=edge.getFunction() == "internal" or edge.getID().startswith(":"),
                speed_limit=float(lane.getSpeed()),
                successors=tuple((c.getViaLaneID() or c.getToLane().getID()) for c in lane.getOutgoing()),
                left_neighbour=neighbours.get("left"), right_neighbour=neighbours.get("right"),
            )
    links, stop_lines, seen_stop = [], [], set()
    for edge in net.getEdges(withInternal=False):
        for lane in edge.getLanes():
            for c in lane.getOutgoing():
                junction = c.getTo().getFromNode().getID() if c.getTo() else ""
                state = c.getState()
                tls = c.getTLSID() or ""
                link = LaneLink(
                    from_lane=lane.getID(), to_lane=c.getToLane().getID(), via=via_chain(net, c), junction=junction,
                    direction=c.getDirection(), priority=LINK_PRIORITY.get(state, "none"), tls_id=tls,
                    link_index=int(c.getTLLinkIndex()) if tls else -1,
                )
                links.append(link)
                line_kind = "traffic_light" if tls else ("stop_sign" if state in ("s", "w") else "")
                if line_kind and lane.getID() not in seen_stop and lane.getID() in lanes:
                    seen_stop.add(lane.getID())
                    shape = lanes[lane.getID()].centreline
                    heading = float(polyline_headings(shape)[-2])
                    stop_lines.append(StopLine(
                        id=f"{junction}:{lane.getID()}", kind=line_kind, lane_id=lane.getID(), junction=junction,
                        position=shape[-1].copy(), heading=heading, width=float(lane.getWidth()), tls_id=tls,
                    ))
    junctions = {}
    for node in net.getNodes():
        shape = node.getShape()
        if node.getType() != "dead_end" and len(shape) >= 3:
            poly = Polygon(shape)
            if poly.is_valid and poly.area > 0:
                junctions[node.getID()] = poly
    pieces = [LineString(lane.centreline).buffer(0.5 * lane.width, cap_style="flat", join_style="mitre")
              for lane in lanes.values() if lane.kind in ("driving", "parking")]
    drivable = shapely.union_all(pieces + list(junctions.values()))
    return MapData(lanes=lanes, links=tuple(links), stop_lines=tuple(stop_lines), junctions=junctions,
                   drivable_area=drivable)


def _lane_change_points(a: np.ndarray, b: np.ndarray, s_from: float, s_to: float, length: float):
    """Blend from lane a to lane b between s_from and s_from+length (arc length of a)."""
    pa, pb = Polyline(a), Polyline(b)
    s = np.arange(s_from, min(s_to, pa.length), 0.5)
    xa, _ = pa.interpolate(s)
    sb, _ = pb.project(xa)
    xb, _ = pb.interpolate(sb)
    w = np.clip((s - s_from) / length, 0.0, 1.0)
    w = w * w * (3 - 2 * w)
    return (1 - w)[:, None] * xa + w[:, None] * xb, w


def build_route(net, map_data: MapData, layout: RoadLayout) -> tuple[Route, list[str]]:
    """The ego's Route along its legs, and its SUMO edge route."""
    pts, lane_ids, commands = [], [], []
    legs = layout.ego_legs

    def add(points, lane_id, command="follow_lane"):
        pts.extend(points)
        lane_ids.extend([lane_id] * len(points))
        commands.extend([command] * len(points))

    k, s_cur = 0, None
    while k < len(legs):
        leg = legs[k]
        lid = f"{leg.edge}_{leg.lane}"
        shape = map_data.lanes[lid].centreline
        poly = Polyline(shape)
        if s_cur is None:  # the route's start, on the first leg
            s_cur = layout.ego_start if layout.ego_start >= 0 else poly.length + layout.ego_start
            s_cur = float(np.clip(s_cur, 0.0, poly.length - 1.0))
        if k + 1 < len(legs) and legs[k + 1].edge == leg.edge:  # a lane change on this edge
            nxt = legs[k + 1]
            nid = f"{nxt.edge}_{nxt.lane}"
            until = float(leg.until if leg.until is not None else 0.5 * poly.length)
            add(list(poly.interpolate(np.arange(s_cur, until, 0.5))[0]), lid)
            blend, w = _lane_change_points(shape, map_data.lanes[nid].centreline, until, until + leg.change_length,
                                           leg.change_length)
            cmd = "change_lane_left" if nxt.lane > leg.lane else "change_lane_right"
            for p, wi in zip(blend, w):
                add([p], lid if wi < 0.5 else nid, cmd)
            s_end, _ = Polyline(map_data.lanes[nid].centreline).project(blend[-1])
            s_cur = float(s_end) + 0.5
        else:
            add(list(poly.interpolate(np.arange(s_cur, poly.length, 0.5))[0]), lid)
            if k + 1 < len(legs):
                _add_via(net, map_data, lid, legs[k + 1], add)
            s_cur = 0.0
        k += 1
    dense = np.array(pts)
    keep = np.concatenate([[True], np.linalg.norm(np.diff(dense, axis=0), axis=1) > 1e-6])
    dense, lane_ids, commands = dense[keep], [lane_ids[i] for i in np.flatnonzero(keep)], [commands[i] for i in np.flatnonzero(keep)]
    dpoly = Polyline(dense)
    if dpoly.length < layout.route_length - 1.0:
        raise RuntimeError(f"the {layout.template} road is {dpoly.length:.0f} m long along the ego's path, "
                           f"shorter than the route ({layout.route_length:.0f} m)")
    cut = dense[: np.searchsorted(dpoly.s, layout.route_length) + 1]
    points = resample_polyline(cut, 1.0)
    points = points[Polyline(points).s <= layout.route_length + 1e-6]
    _, near = _nearest_dense(dense, points)
    ids = tuple(lane_ids[i] for i in near)
    in_junction = np.array([map_data.lanes[i].in_junction for i in ids])
    command = np.array([COMMAND_INDEX[commands[i]] for i in near], dtype=np.int8)
    # The turn command also applies on the lead-in to a junction, as CARLA's route planner gives it.
    s = Polyline(points).s
    for j in np.flatnonzero(in_junction):
        lead = (s >= s[j] - COMMAND_LEAD_IN) & (s < s[j]) & ~in_junction
        command[lead & (command == COMMAND_INDEX["follow_lane"])] = command[j]
    n_targets = max(int(np.ceil(s[-1] / TARGET_SPACING)), 1)
    tgt_idx = np.unique(np.concatenate([np.searchsorted(s, np.arange(1, n_targets) * TARGET_SPACING), [len(s) - 1]]))
    route = Route(points=points, lane_ids=ids, in_junction=in_junction, command=command,
                  target_points=points[tgt_idx], target_commands=command[tgt_idx])
    edges: list = []
    for lid in ids:
        e = map_data.lanes[lid].road_id
        if not e.startswith(":") and (not edges or edges[-1] != e):
            edges.append(e)
    for leg in legs:  # the SUMO route needs every edge of the legs, also those beyond the route's end
        if leg.edge not in edges:
            edges.append(leg.edge)
    return route, edges


def _nearest_dense(dense: np.ndarray, points: np.ndarray):
    s_dense = Polyline(dense).s
    s_pts = Polyline(points).s
    idx = np.clip(np.searchsorted(s_dense, s_pts), 0, len(dense) - 1)
    return s_dense, idx


def _add_via(net, map_data, from_lane: str, leg, add) -> None:
    target = f"{leg.edge}_{leg.lane}"
    for link in map_data.links:
        if link.from_lane == from_lane and link.to_lane == target:
            command = TURN_COMMAND.get(link.direction, "straight")
            for via in link.via:
                shape = map_data.lanes[via].centreline if via in map_data.lanes else None
                if shape is None:
                    continue
                poly = Polyline(shape)
                add(list(poly.interpolate(np.arange(0.0, poly.length, 0.5))[0]), via, command)
            return
    raise RuntimeError(f"no connection from lane {from_lane} to lane {target} in the generated network")
