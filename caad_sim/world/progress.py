"""Monotone progress of a point along a Route, searched in a forward window."""

import numpy as np

from caad_sim.world.types import Route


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
