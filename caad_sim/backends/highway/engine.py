"""HighwayBackend: the scenario library on highway-env's kinematic traffic (IDM + MOBIL).

It shares everything above the traffic model with the SUMO backend: the road templates, the
netconvert-built lane geometry (so MapData and the Route are the same on both engines), the
scenario actors and the Scene read-out. Only the engine under the TraCI calls differs."""

from __future__ import annotations

import functools

from caad_sim import EGO_LENGTH, EGO_WIDTH
from caad_sim.backends.base import EngineError
from caad_sim.backends.sumo.engine import NETWORKS_KEPT, VTYPES, SumoBackend, background_flows, load_network
from caad_sim.core.errors import SpecError

# Scenario types on highways and straight or curved roads, with no junction, light, pedestrian or
# emergency vehicle: what a kinematic IDM/MOBIL traffic model can play faithfully.
SUPPORTED_TYPES = (
    "Accident", "ConstructionObstacle", "ControlLoss", "HardBreakRoute", "HazardAtSideLane", "HighwayCutIn",
    "HighwayExit", "MergerIntoSlowTraffic", "MergerIntoSlowTrafficV2", "ParkedObstacle", "ParkingCutIn",
    "SequentialLaneChange", "StaticCutIn",
)
WHY_NOT = ("highway-env has no traffic lights, stop signs, junction right of way, pedestrians or "
           "opposite-lane overtaking; run it with --backend sumo")



@functools.lru_cache(maxsize=NETWORKS_KEPT)
def road_graph(net_path: str):
    """highway-env's road graph of a generated network, kept as long as its parsed network."""
    from caad_sim.backends.highway.network import build_road_graph

    return build_road_graph(load_network(net_path)[1])


def refuse(scenario_type: str) -> str | None:
    """None if highway-env plays this type, else the reason (which engine can)."""
    return None if scenario_type in SUPPORTED_TYPES else WHY_NOT


class HighwayBackend(SumoBackend):
    name = "highway"

    def reset(self, scenario, seed, ego_size=(EGO_LENGTH, EGO_WIDTH)):
        entry = scenario.entry
        why = refuse(entry.scenario_type)
        if why:
            raise SpecError(entry.source or "route entry", "scenario_type", f"a type the highway engine plays ({why})",
                            entry.scenario_type)
        return super().reset(scenario, seed, ego_size)

    def _start_engine(self, net_path, layout, spec, seed):
        from caad_sim.backends.highway.traci import HighwayTraci, vtype_table

        try:
            graph = road_graph(net_path)
            vtypes = vtype_table(VTYPES)
            vtypes["ego"].update(length=self.ego_length, width=self.ego_width)
            self.ls = HighwayTraci(self.map, graph, vtypes, background_flows(layout, spec), seed % (2**31))
        except Exception as e:
            raise EngineError(f"highway-env failed to start: {e}") from e
