"""Backend-agnostic world types: the MapData, Route and Scene contracts of DESIGN.md.

All arrays are numpy, SI units, world frame x east / y north / yaw counter-clockwise from +x.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import cached_property
from types import MappingProxyType

import numpy as np
import shapely
from shapely.geometry import Polygon

from caad_sim import EGO_LENGTH, EGO_WIDTH
from caad_sim.core.vocab import AgentKind, AgentRole, LaneKind
from caad_sim.geometry.polyline import Polyline, offset_polyline

LANE_KINDS = tuple(LaneKind)  # the Observation's lane kind indices
DEFAULT_SPEED_LIMIT = 13.9  # m/s (50 km/h): a lane whose road sets none
AGENT_KINDS = tuple(AgentKind)  # the Observation's agent kind indices
VEHICLE_KINDS = (AgentKind.CAR, AgentKind.TRUCK, AgentKind.BUS, AgentKind.BICYCLE, AgentKind.EMERGENCY)
MOTOR_KINDS = (AgentKind.CAR, AgentKind.TRUCK, AgentKind.BUS, AgentKind.EMERGENCY)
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

    def __reduce__(self):
        # read-only views do not pickle: a privileged policy in a process of its own is sent the
        # map as plain dicts, rebuilt (caches included) on its side
        return MapData, (dict(self.lanes), self.links, self.stop_lines, dict(self.junctions), self.drivable_area)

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
        a, d = np.concatenate(a), np.concatenate(d)
        self._seg.update(
            lane_of=np.asarray(ids, dtype=int), a=a, d=d, width=np.asarray(width), kind=np.asarray(kinds),
            lane_ids=list(self.lanes.keys()),
            # the columns apart and contiguous, for the per-step distance query
            ax=a[:, 0].copy(), ay=a[:, 1].copy(), dx=d[:, 0].copy(), dy=d[:, 1].copy(),
            len2=np.maximum(d[:, 0] * d[:, 0] + d[:, 1] * d[:, 1], 1e-12),
        )

    def _segment_distances(self, xy, kinds) -> np.ndarray:
        """Distance from one point to every centreline segment (inf for lanes of other kinds)."""
        seg = self._seg
        mask = seg.get(("kinds", kinds))
        if mask is None:
            mask = seg[("kinds", kinds)] = np.isin(seg["kind"], kinds)
        x, y = float(xy[0]), float(xy[1])
        rx, ry, dx, dy = x - seg["ax"], y - seg["ay"], seg["dx"], seg["dy"]
        t = np.minimum(np.maximum((rx * dx + ry * dy) / seg["len2"], 0.0), 1.0)
        px, py = rx - t * dx, ry - t * dy
        return np.where(mask, np.sqrt(px * px + py * py), np.inf)

    def lane_distances(self, xy, kinds=("driving", "parking")):
        """For one point: distance to each lane's centreline (inf for lanes of other kinds), and the
        heading of the closest segment of each lane. Returns (lane_ids, distance, heading)."""
        seg = self._seg
        dist = self._segment_distances(xy, tuple(kinds))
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
        """(lane, distance to its centreline, heading there) of the closest lane of the given kinds.
        Segments are stored lane by lane, so the first closest segment is that of the first closest
        lane, as lane_distances would pick it."""
        seg = self._seg
        dist = self._segment_distances(xy, tuple(kinds))
        i = int(np.argmin(dist))
        d = seg["d"][i]
        return self.lanes[seg["lane_ids"][seg["lane_of"][i]]], float(dist[i]), float(np.arctan2(d[1], d[0]))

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
    def forward(self) -> np.ndarray:
        """(N, 2) unit travel direction at each point."""
        return np.stack([np.cos(self.heading), np.sin(self.heading)], axis=-1)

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
    length: float = EGO_LENGTH
    width: float = EGO_WIDTH

    @property
    def xy(self) -> np.ndarray:
        return np.array([self.x, self.y])


ROW_KEY = {"ids": "id"}  # an agent row's key for a field, where it differs from the field's name
ROW_DEFAULT = {"turn_signal": 0}  # a field an agent row may leave out (a scripted actor has no blinker)


def row_value(row: dict, field: str):
    """An agent row's value for an Agents field: its key by ROW_KEY, ROW_DEFAULT where it is left out."""
    return row.get(ROW_KEY.get(field, field), ROW_DEFAULT.get(field))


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
    turn_signal: np.ndarray  # (n,) int: +1 left blinker, -1 right, 0 none (or both: hazard lights)

    def __len__(self) -> int:
        return len(self.ids)

    @staticmethod
    def empty() -> Agents:
        z = np.zeros(0)
        s = np.zeros(0, dtype="<U1")
        b = np.zeros(0, dtype=bool)
        return Agents(s, s, s, s, z, z, z, z, z, z, b, b, np.zeros(0, dtype=int))

    @staticmethod
    def from_rows(rows: list[dict]) -> Agents:
        """From one dict per agent, keyed as the fields but for "id"."""
        return Agents.from_columns({f: [row_value(r, f) for r in rows] for f in Agents.__dataclass_fields__})

    @staticmethod
    def from_columns(columns: dict[str, list]) -> Agents:
        """From one list per field (the fields' names), as a backend reads them."""
        if not columns["ids"]:
            return Agents.empty()
        text = ("ids", "kind", "type_id", "role")
        flags = ("emergency_lights", "door_open")
        return Agents(**{k: np.array(v, dtype=str if k in text else bool if k in flags else int if k == "turn_signal" else float)
                         for k, v in columns.items()})

    def select(self, mask) -> Agents:
        return Agents(**{k: getattr(self, k)[mask] for k in self.__dataclass_fields__})

    @cached_property
    def background_vehicles(self) -> np.ndarray:
        """(n,) bool: background traffic that drives (Bench2Drive's min-speed reference)."""
        return np.array([r == AgentRole.BACKGROUND and k in VEHICLE_KINDS for r, k in zip(self.role.tolist(), self.kind.tolist())],
                        dtype=bool)


@dataclass(frozen=True)
class ScenarioState:
    """What the scenario script tells the criteria and the runner this step: the state the
    leaderboard keeps on its py_trees blackboard. Written by the backend and its scenario actors
    only; policies never read it (a learned policy gets the Observation)."""

    started_at: float | None = None  # s of simulated time at which the ego reached the trigger
    running: bool = False  # started and not yet ended (a scenario may end some metres after its trigger)
    # ActorBlocked applies; off while a scenario with a timeout runs (the leaderboard's AC_SwitchActorBlockedTest)
    actor_blocked_test: bool = True
    # OutsideRouteLanes counts driving against traffic; off while a scenario lets the ego use the
    # opposite lane (AC_SwitchWrongDirectionTest)
    wrong_direction_test: bool = True
    emergency_vehicle: str = ""  # id of the emergency vehicle the ego must let pass, while it comes up
    control_noise: tuple[float, float] = (0.0, 0.0)  # ControlLoss: m/s^2 and rad added to the ego's controls


@dataclass(frozen=True)
class Scene:
    step: int
    time: float
    ego: EgoState
    agents: Agents
    signals: Mapping[str, str]  # stop line id -> red | yellow | green (traffic lights) or stop (stop signs)
    scenario: ScenarioState = ScenarioState()
    # Privileged: each signalised junction link (by its first internal lane) -> SUMO's link state
    # letter (G, g, y, r, ...). Read by the expert only.
    link_states: Mapping[str, str] = field(default_factory=dict)
    scenario_events: tuple[str, ...] = ()  # what the scenario script did this step, for the event log
