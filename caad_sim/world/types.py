"""Backend-agnostic world types: the MapData, Route and Scene contracts of DESIGN.md.

All arrays are numpy, SI units, world frame x east / y north / yaw counter-clockwise from +x.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from types import MappingProxyType
from typing import Mapping

import numpy as np
import shapely
from shapely.geometry import Polygon

from caad_sim.geometry.polyline import Polyline, offset_polyline

LANE_KINDS = ("driving", "parking", "bike", "sidewalk")
AGENT_KINDS = ("car", "truck", "bus", "bicycle", "pedestrian", "emergency", "static")
COMMANDS = ("follow_lane", "left", "right", "straight", "change_lane_left", "change_lane_right")
COMMAND_INDEX = {c: i for i, c in enumerate(COMMANDS)}
# Who has the right of way on a junction link, from the ego's side of it.
LINK_PRIORITIES = ("major", "minor", "stop", "allway_stop", "right_before_left", "signal", "none")


@dataclass(frozen=True)
class Lane:
    id: str
    road_id: str
    index: int  # 0 = rightmost lane of its road
    centreline: np.ndarray  # (N, 2)
    width: float
    kind: str
    in_junction: bool
    speed_limit: float
    successors: tuple[str, ...] = ()
    left_neighbour: str | None = None  # same-direction lane to the left, if any
    right_neighbour: str | None = None

    @cached_property
    def polyline(self) -> Polyline:
        return Polyline(self.centreline)

    @property
    def left_boundary(self) -> np.ndarray:
        return offset_polyline(self.centreline, 0.5 * self.width)

    @property
    def right_boundary(self) -> np.ndarray:
        return offset_polyline(self.centreline, -0.5 * self.width)


@dataclass(frozen=True)
class LaneLink:
    """A connection through a junction from one lane to another, with the internal lanes it drives on."""

    from_lane: str
    to_lane: str
    via: tuple[str, ...]  # internal (junction) lanes in driving order
    junction: str
    direction: str  # s, l, r, t (turnaround), as SUMO writes it
    priority: str  # one of LINK_PRIORITIES
    tls_id: str = ""
    link_index: int = -1


@dataclass(frozen=True)
class StopLine:
    """Where a vehicle on `lane_id` must stop for a traffic light or a stop sign."""

    id: str
    kind: str  # traffic_light | stop_sign
    lane_id: str
    junction: str
    position: np.ndarray  # (2,) centre of the line, on the lane centreline
    heading: float  # travel direction of the governed lane
    width: float  # lane width
    tls_id: str = ""

    @property
    def segment(self) -> np.ndarray:
        """The line across the lane, +-0.6 lane widths from its centre (CARLA's stop-waypoint line)."""
        n = np.array([-np.sin(self.heading), np.cos(self.heading)])
        return np.stack([self.position + 0.6 * self.width * n, self.position - 0.6 * self.width * n])


@dataclass(frozen=True)
class MapData:
    lanes: Mapping[str, Lane]
    links: tuple[LaneLink, ...]
    stop_lines: tuple[StopLine, ...]
    junctions: Mapping[str, Polygon]
    drivable_area: Polygon
    _seg: dict = field(default_factory=dict, repr=False, compare=False)

    def __post_init__(self):
        shapely.prepare(self.drivable_area)
        object.__setattr__(self, "lanes", MappingProxyType(dict(self.lanes)))
        object.__setattr__(self, "junctions", MappingProxyType(dict(self.junctions)))
        ids, a, d, width, kinds = [], [], [], [], []
        for k, lane in enumerate(self.lanes.values()):
            pts = lane.centreline
            ids.extend([k] * (len(pts) - 1))
            a.append(pts[:-1])
            d.append(pts[1:] - pts[:-1])
            width.extend([lane.width] * (len(pts) - 1))
            kinds.extend([lane.kind] * (len(pts) - 1))
        self._seg.update(
            lane_of=np.asarray(ids, dtype=int), a=np.concatenate(a), d=np.concatenate(d),
            width=np.asarray(width), kind=np.asarray(kinds), lane_ids=list(self.lanes.keys()),
        )

    def lane_distances(self, xy, kinds=("driving", "parking")):
        """For one point: distance to each lane's centreline (inf for lanes of other kinds), and the
        heading of the closest segment of each lane. Returns (lane_ids, distance, heading)."""
        seg = self._seg
        rel = np.asarray(xy, dtype=float) - seg["a"]
        len2 = np.maximum(np.einsum("ij,ij->i", seg["d"], seg["d"]), 1e-12)
        t = np.clip(np.einsum("ij,ij->i", rel, seg["d"]) / len2, 0.0, 1.0)
        dist = np.linalg.norm(rel - t[:, None] * seg["d"], axis=1)
        dist = np.where(np.isin(seg["kind"], kinds), dist, np.inf)
        n = len(seg["lane_ids"])
        best = np.full(n, np.inf)
        np.minimum.at(best, seg["lane_of"], dist)
        # heading of the closest segment per lane
        order = np.lexsort((dist, seg["lane_of"]))
        first = order[np.concatenate([[True], np.diff(seg["lane_of"][order]) != 0])]
        heading = np.full(n, np.nan)
        heading[seg["lane_of"][first]] = np.arctan2(seg["d"][first, 1], seg["d"][first, 0])
        return seg["lane_ids"], best, heading

    def nearest_lane(self, xy, kinds=("driving", "parking")):
        """(lane, distance to its centreline, heading there) of the closest lane of the given kinds."""
        ids, dist, heading = self.lane_distances(xy, kinds)
        k = int(np.argmin(dist))
        return self.lanes[ids[k]], float(dist[k]), float(heading[k])

    def link_via(self, lane_id: str) -> LaneLink | None:
        """The junction link whose internal lanes include `lane_id`."""
        for link in self.links:
            if lane_id in link.via:
                return link
        return None


@dataclass(frozen=True)
class Route:
    """The ego's path densified to 1 m, as the leaderboard densifies route waypoints."""

    points: np.ndarray  # (N, 2)
    lane_ids: tuple[str, ...]  # lane under each point
    in_junction: np.ndarray  # (N,) bool
    command: np.ndarray  # (N,) int8 index into COMMANDS
    target_points: np.ndarray  # (M, 2) sparse targets, as the CARLA leaderboard gives them
    target_commands: np.ndarray  # (M,) int8
    s: np.ndarray = field(init=False)
    heading: np.ndarray = field(init=False)

    def __post_init__(self):
        poly = Polyline(self.points)
        object.__setattr__(self, "s", poly.s)
        object.__setattr__(self, "heading", poly.heading)

    @property
    def length(self) -> float:
        return float(self.s[-1])

    @cached_property
    def polyline(self) -> Polyline:
        return Polyline(self.points)

    @property
    def first_junction_index(self) -> int | None:
        idx = np.flatnonzero(self.in_junction)
        return int(idx[0]) if len(idx) else None


@dataclass(frozen=True)
class EgoState:
    x: float
    y: float
    yaw: float
    speed: float
    acc_lon: float = 0.0
    acc_lat: float = 0.0
    yaw_rate: float = 0.0
    steer: float = 0.0
    length: float = 4.89  # Lincoln MKZ 2020, the Bench2Drive ego
    width: float = 1.84

    @property
    def xy(self) -> np.ndarray:
        return np.array([self.x, self.y])


@dataclass(frozen=True)
class Agents:
    """Struct of arrays, one row per agent."""

    ids: np.ndarray  # (n,) str
    kind: np.ndarray  # (n,) str, one of AGENT_KINDS
    type_id: np.ndarray  # (n,) str, CARLA-style type name used in infraction messages
    role: np.ndarray  # (n,) str: background | scenario | parked | flow (a blind actor flow: ignores the ego)
    x: np.ndarray
    y: np.ndarray
    yaw: np.ndarray
    speed: np.ndarray
    length: np.ndarray
    width: np.ndarray
    emergency_lights: np.ndarray  # (n,) bool
    door_open: np.ndarray  # (n,) bool

    def __len__(self) -> int:
        return len(self.ids)

    @staticmethod
    def empty() -> "Agents":
        z = np.zeros(0)
        s = np.zeros(0, dtype="<U1")
        b = np.zeros(0, dtype=bool)
        return Agents(s, s, s, s, z, z, z, z, z, z, b, b)

    @staticmethod
    def from_rows(rows: list[dict]) -> "Agents":
        if not rows:
            return Agents.empty()
        col = lambda k, dt=float: np.array([r[k] for r in rows], dtype=dt)  # noqa: E731
        return Agents(
            ids=col("id", str), kind=col("kind", str), type_id=col("type_id", str), role=col("role", str),
            x=col("x"), y=col("y"), yaw=col("yaw"), speed=col("speed"), length=col("length"), width=col("width"),
            emergency_lights=col("emergency_lights", bool), door_open=col("door_open", bool),
        )

    def select(self, mask) -> "Agents":
        return Agents(**{k: getattr(self, k)[mask] for k in self.__dataclass_fields__})


@dataclass(frozen=True)
class Scene:
    step: int
    time: float
    ego: EgoState
    agents: Agents
    signals: Mapping[str, str]  # stop line id -> red | yellow | green (traffic lights) or stop (stop signs)
    # Scenario state the criteria need, as the leaderboard's blackboard carries it:
    # actor_blocked_test (bool), wrong_direction_test (bool), scenario_started (bool), emergency_vehicle (id or "").
    blackboard: Mapping[str, object] = field(default_factory=dict)
    scenario_events: tuple[str, ...] = ()  # what the scenario script did this step, for the event log
