"""Hand-built worlds for unit tests: a straight two-way road (MapData + Route), agents and Scenes."""

import numpy as np
import shapely
from shapely.geometry import LineString

from caad_sim.core.types import Agents, EgoState, Lane, MapData, Route, ScenarioState, Scene, StopLine

LANE_W = 3.5


def straight_map(stop: str | None = None) -> MapData:
    """Eastbound lane 'e_0' on y=0 and westbound 'w_0' on y=3.5, 0..300 m; a stop line at x=100."""
    e = Lane("e_0", "e", 0, np.array([[0.0, 0.0], [300.0, 0.0]]), LANE_W, "driving", False, 13.9)
    w = Lane("w_0", "w", 0, np.array([[300.0, LANE_W], [0.0, LANE_W]]), LANE_W, "driving", False, 13.9)
    area = shapely.union_all([LineString(lane.centreline).buffer(LANE_W / 2, cap_style="flat") for lane in (e, w)])
    stops = ()
    if stop:
        stops = (StopLine("J:e_0", stop, "e_0", "J", np.array([100.0, 0.0]), 0.0, LANE_W, "J" if stop == "traffic_light" else ""),)
    return MapData(lanes={"e_0": e, "w_0": w}, links=(), stop_lines=stops, junctions={}, drivable_area=area)


def straight_route(length: int = 150) -> Route:
    pts = np.stack([np.arange(0.0, length + 1.0), np.zeros(length + 1)], -1)
    n = len(pts)
    return Route(pts, ("e_0",) * n, np.zeros(n, dtype=bool), np.zeros(n, dtype=np.int8), pts[[-1]], np.zeros(1, dtype=np.int8))


def agents(rows) -> Agents:
    full = []
    for r in rows:
        d = {"id": "a", "kind": "car", "type_id": "vehicle.car", "role": "background", "x": 0.0, "y": 0.0, "yaw": 0.0,
             "speed": 0.0, "length": 4.6, "width": 1.85, "emergency_lights": False, "door_open": False}
        d.update(r)
        full.append(d)
    return Agents.from_rows(full)


def scene(step, x, y=0.0, yaw=0.0, speed=5.0, agent_rows=(), signals=None, **scenario) -> Scene:
    """A Scene at `step`; keyword arguments beyond these are ScenarioState fields."""
    return Scene(step=step, time=round(step * 0.1, 6), ego=EgoState(x, y, yaw, speed), agents=agents(agent_rows),
                 signals=signals or {}, scenario=ScenarioState(**scenario))
