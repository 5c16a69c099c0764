"""Traffic-light events: a light that turns red on the ego (upstream's red-light runners and signalised turns)."""


from __future__ import annotations

from caad_sim.actors.base import Actor, behaviour
from caad_sim.scenario import models


@behaviour(models.TrafficLightSpec)
class TrafficLightEvent(Actor):
    """At the trigger, switches the light governing the ego's turn to `state` (red or green) and
    holds it for `hold_s`; the signal program then runs on as usual.

    CARLA's signalised junction scenarios freeze the lights instead, which `green_with` (edges)
    and `red_s` reproduce: at the trigger the ego's light is red and those edges' green for
    `red_s` seconds (the scenario's `green_light_delay`), then the ego's light turns green too, by
    default as a permissive green ('g': it yields to them where their paths cross; `ego_green: G`
    where it merges behind them instead), and every other light stays red.

    `freeze` plays a fixed sequence from the trigger instead, as the Vanilla types' TrafficLightFreezer:
    [{ego: red|green, s: seconds}, ...], every other light red; after the last timed entry the signal
    program runs on, and an entry without `s` holds for good; `from_start` plays it from the route's
    first step instead of the trigger."""

    spec: models.TrafficLightSpec

    def setup(self):
        ctx, spec = self.ctx, self.spec
        route_lanes = set(ctx.route.lane_ids)
        self.link = next((lk for lk in ctx.map.links if lk.tls_id and lk.via and lk.via[0] in route_lanes), None)
        if self.link is None:
            raise RuntimeError("TrafficLightEvent needs a route through a signalised junction")
        logic = ctx.ls.trafficlight.getAllProgramLogics(self.link.tls_id)[0]
        states = [p.state for p in logic.phases]
        i = self.link.link_index
        self.state = spec.state
        if self.state == "red":
            cand = [k for k, st in enumerate(states) if st[i] in "rs" and "G" in st]
        else:
            cand = [k for k, st in enumerate(states) if st[i] in "Gg"]
        self.phase = cand[0]
        self.hold_s = float(spec.hold_s)
        self.green_with = set(spec.green_with or [])
        self.red_s = float(spec.red_s)
        self.switch_at = None
        self.freeze = list(spec.freeze or [])
        self.frozen_at = None
        if self.green_with or self.freeze:
            roads = {lane.road_id for lane in ctx.map.lanes.values() if not lane.road_id.startswith(":")}
            if not self.green_with <= roads:
                raise RuntimeError(f"traffic_light green_with: expected edges of this road ({', '.join(sorted(roads))}), "
                                   f"got {sorted(self.green_with - roads)}")
            edge_of = {lk.link_index: ctx.map.lanes[lk.from_lane].road_id for lk in ctx.map.links
                       if lk.tls_id == self.link.tls_id and lk.from_lane in ctx.map.lanes}
            ego_edge = ctx.map.lanes[self.link.from_lane].road_id

            def frozen(ego_char):
                return "".join("G" if edge_of.get(j) in self.green_with else ego_char if edge_of.get(j) == ego_edge
                               else "r" for j in range(len(states[0])))
            self.frozen_red, self.frozen_green = frozen("r"), frozen(spec.ego_green)
        start = spec.initial or ("green" if self.state == "red" else "red")
        init = [k for k, st in enumerate(states) if (st[i] in "Gg") == (start == "green")]
        ctx.ls.trafficlight.setPhase(self.link.tls_id, init[0])
        if self.freeze and spec.from_start:
            self.triggered = True
            return self._next_frozen(0.0)
        return []

    def _clear_entry_and_junction(self):
        """Upstream's HandleJunctionScenario(clear_junction, clear_ego_entry): background vehicles
        on the ego's entry road and inside the junction are removed, so that none waits there for
        ever on the frozen lights."""
        ls = self.ctx.ls
        entry = self.ctx.map.lanes[self.link.from_lane].road_id
        for vid in ls.vehicle.getIDList():
            road = ls.vehicle.getRoadID(vid)
            if vid.startswith("bg.") and (road == entry or road.startswith(":")):
                ls.vehicle.remove(vid)

    def _next_frozen(self, time) -> list[str]:
        tl, tls = self.ctx.ls.trafficlight, self.link.tls_id
        if not self.freeze:
            self.frozen_at = None
            tl.setProgram(tls, "0")  # the signal program runs on from where it is
            return [f"light {tls} runs its program again"]
        step = self.freeze.pop(0)
        ego = step.ego
        tl.setRedYellowGreenState(tls, self.frozen_red if ego == "red" else self.frozen_green)
        hold = step.s
        self.frozen_at = None if hold is None else time + float(hold)
        return [f"light {tls} frozen: {ego} for the ego" + (f" for {float(hold):g} s" if hold is not None else "")
                + ", red for the others"]

    def update(self, progress, time):
        tl, tls = self.ctx.ls.trafficlight, self.link.tls_id
        if self.frozen_at is not None and time >= self.frozen_at - 1e-6:
            return self._next_frozen(time)
        if self.switch_at is not None and time >= self.switch_at - 1e-6:
            self.switch_at = None
            tl.setRedYellowGreenState(tls, self.frozen_green)
            return [f"light {tls} turns green for the ego, with {', '.join(sorted(self.green_with))}"]
        if self.triggered or progress < self.ctx.entry.trigger_at_m:
            return []
        self.triggered = True
        if self.freeze:
            return self._next_frozen(time)
        if self.green_with:
            self._clear_entry_and_junction()
            tl.setRedYellowGreenState(tls, self.frozen_red)
            self.switch_at = time + self.red_s
            return [f"light {tls} frozen: red for the ego for {self.red_s:.0f} s, green for {', '.join(sorted(self.green_with))}"]
        tl.setPhase(tls, self.phase)
        tl.setPhaseDuration(tls, self.hold_s)
        return [f"light {tls} turns {self.state} for the ego for {self.hold_s:.0f} s"]
