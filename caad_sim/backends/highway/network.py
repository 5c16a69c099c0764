"""MapData -> a highway-env RoadNetwork with the very lanes of the map.

Every SUMO edge (normal or internal) becomes one highway-env road, its lanes in SUMO index order,
so that side-by-side lanes are lane-change neighbours. Road nodes are edge boundaries: a normal
edge E runs from "E<" to "E>"; an internal (junction) edge starts where its incoming edge ends and
ends where its outgoing edge starts. The graph then has no loops (highway-env U-turns on loops)
and lanes meet end to start as in SUMO."""

from __future__ import annotations

from collections import defaultdict
from dataclasses import dataclass
from typing import Any

import numpy as np

from caad_sim.core.types import MapData
from caad_sim.geometry.polyline import Polyline


def _is_walking(lane) -> bool:
    return lane.in_junction and lane.kind == "sidewalk"  # walking areas and crossings: no vehicle goes there


@dataclass
class RoadGraph:
    network: Any  # highway_env RoadNetwork
    index_of: dict  # SUMO lane id -> (from, to, i)
    lane_of: dict  # (from, to, i) -> SUMO lane id
    start: dict  # edge id -> start node
    end: dict  # edge id -> end node

    def edge_route(self, edges: list[str]) -> list[tuple]:
        """A highway-env route (lane indices, id None = the closest lane) over SUMO normal edges,
        through the junction roads between them."""
        out = []
        for k, e in enumerate(edges):
            out.append((self.start[e], self.end[e], None))
            if k + 1 < len(edges):
                path = next(iter(self.network.bfs_paths(self.end[e], self.start[edges[k + 1]])), None)
                if path:
                    nodes = path if path[0] == self.end[e] else [self.end[e], *path]
                    out += [(a, b, None) for a, b in zip(nodes[:-1], nodes[1:])]
        return out


def _polyline_lane_class():
    from highway_env.road.lane import AbstractLane

    class PolylineLane(AbstractLane):
        """A lane on the map's own centreline, projected with caad-sim's vectorised polyline
        (highway-env's spline lane walks its segments in Python, 40 ms a step on a curved road).
        A vehicle is on it only when its centre is: the stock 1 m margin has IDMs stop for cones
        standing in the next lane."""

        def __init__(self, points, width, speed_limit, forbidden):
            self.line = Polyline(np.asarray(points, dtype=float))
            self.length = float(self.line.length)
            self.width, self.speed_limit, self.forbidden = float(width), float(speed_limit), bool(forbidden)
            self.line_types, self.priority = None, 0
            d0 = self.line.points[1] - self.line.points[0]
            d1 = self.line.points[-1] - self.line.points[-2]
            self._ends = (d0 / np.linalg.norm(d0), d1 / np.linalg.norm(d1))  # to extend position() straight on

        def position(self, longitudinal, lateral):
            s = float(longitudinal)
            xy, h = self.line.interpolate(min(max(s, 0.0), self.length))
            xy = np.asarray(xy, dtype=float)
            if s < 0.0 or s > self.length:  # straight on beyond either end
                xy = xy + (s - min(max(s, 0.0), self.length)) * self._ends[0 if s < 0 else 1]
            h = float(h)
            return xy + lateral * np.array([-np.sin(h), np.cos(h)])

        def heading_at(self, longitudinal):
            return float(self.line.interpolate(min(max(float(longitudinal), 0.0), self.length))[1])

        def width_at(self, longitudinal):
            return self.width

        def local_coordinates(self, position):
            s, lat = self.line.project(np.asarray(position, dtype=float), extend=True)
            return float(s), float(lat)

        def on_lane(self, position, longitudinal=None, lateral=None, margin=0.0):
            return super().on_lane(position, longitudinal, lateral, 0.0)

        def to_config(self):
            return {"class_path": "caad_sim.backends.highway.network.PolylineLane",
                    "config": {"points": self.line.points.tolist(), "width": self.width}}

    return PolylineLane


def _straight_lane_class():
    from highway_env.road.lane import StraightLane

    class StrictStraightLane(StraightLane):
        """highway-env's analytic straight lane (three times faster to project onto than a
        polyline), with the same centre-on-lane rule as PolylineLane."""

        def on_lane(self, position, longitudinal=None, lateral=None, margin=0.0):
            return super().on_lane(position, longitudinal, lateral, 0.0)

    return StrictStraightLane


def build_road_graph(map_data: MapData) -> RoadGraph:
    from highway_env.road.road import RoadNetwork

    PolylineLane, StraightLane = _polyline_lane_class(), _straight_lane_class()  # noqa: N806

    by_edge: dict[str, list] = defaultdict(list)
    for lane in map_data.lanes.values():
        if not _is_walking(lane):
            by_edge[lane.road_id].append(lane)
    edge_of = {lid: lane.road_id for lid, lane in map_data.lanes.items()}
    succ_edges: dict[str, set] = defaultdict(set)
    pred_edges: dict[str, set] = defaultdict(set)
    for lane in map_data.lanes.values():
        for s in lane.successors:
            if s in edge_of and edge_of[s] in by_edge and lane.road_id in by_edge:
                succ_edges[lane.road_id].add(edge_of[s])
                pred_edges[edge_of[s]].add(lane.road_id)
    internal = {e: lanes[0].in_junction for e, lanes in by_edge.items()}
    start, end = {}, {}

    def start_of(e):
        if e not in start:
            preds = sorted(pred_edges.get(e, ()))
            start[e] = f"{e}<" if not internal[e] or not preds else end_of(preds[0])
        return start[e]

    def end_of(e):
        if e not in end:
            succs = sorted(succ_edges.get(e, ()))
            if internal[e] and succs and not internal[succs[0]]:
                end[e] = f"{succs[0]}<"
            else:
                end[e] = f"{e}>"
        return end[e]

    net = RoadNetwork()
    index_of, lane_of = {}, {}
    for e in sorted(by_edge):
        a, b = start_of(e), end_of(e)
        for lane in sorted(by_edge[e], key=lambda ln: ln.index):
            pts = np.asarray(lane.centreline, dtype=float)
            keep = np.r_[True, np.linalg.norm(np.diff(pts, axis=0), axis=1) > 1e-6]
            pts = pts[keep]
            forbidden = lane.kind != "driving"
            if len(pts) == 2:
                hw = StraightLane(pts[0], pts[1], width=lane.width, forbidden=forbidden, speed_limit=lane.speed_limit)
            else:
                hw = PolylineLane(pts, lane.width, lane.speed_limit, forbidden)
            net.add_lane(a, b, hw)
            idx = (a, b, len(net.graph[a][b]) - 1)
            index_of[lane.id], lane_of[idx] = idx, lane.id
    return RoadGraph(net, index_of, lane_of, start, end)
