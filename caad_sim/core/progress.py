"""Monotone progress of a point along a Route, searched in a forward window."""

import numpy as np

from caad_sim.core.types import MapData, Route, StopLine


def stop_lines_on(map_data: MapData, route: Route) -> list[tuple[float, StopLine]]:
    """(route s, stop line) of every stop line on a lane of the route, in route order."""
    on_route = set(route.lane_ids)
    lines = [(float(route.polyline.project(sl.position)[0]), sl) for sl in map_data.stop_lines if sl.lane_id in on_route]
    return sorted(lines, key=lambda t: t[0])


class RouteTracker:
    WINDOW = 30  # route points (1 m apart) searched ahead of the last match

    def __init__(self, route: Route):
        self.route = route
        self.index = 0

    def update(self, xy) -> float:
        lo = self.index
        hi = min(lo + self.WINDOW, len(self.route.points))
        pts = self.route.points[lo:hi]
        dx, dy = pts[:, 0] - float(xy[0]), pts[:, 1] - float(xy[1])
        self.index = lo + int(np.argmin(dx * dx + dy * dy))  # the nearest point of the window
        return float(self.route.s[self.index])
