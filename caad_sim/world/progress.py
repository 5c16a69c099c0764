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
        d = np.linalg.norm(self.route.points[lo:hi] - np.asarray(xy, dtype=float), axis=1)
        self.index = lo + int(np.argmin(d))
        return float(self.route.s[self.index])
