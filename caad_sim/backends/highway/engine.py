"""HighwayBackend: the scenario library on highway-env's kinematic traffic (IDM + MOBIL).

It shares everything above the traffic model with the SUMO backend: the road templates, the
netconvert-built lane geometry (so MapData and the Route are the same on both engines), the
scenario actors and the Scene read-out. Only the engine under the TraCI calls differs."""

from __future__ import annotations

import functools

from caad_sim import EGO_LENGTH, EGO_WIDTH
from caad_sim.backends.registry import ENGINES
from caad_sim.backends.sumo.engine import VTYPES, SumoBackend, background_flows, load_network
from caad_sim.core.engine import EngineError
from caad_sim.core.errors import SpecError
from caad_sim.scenario.netcache import NETS_KEPT


@functools.lru_cache(maxsize=NETS_KEPT)
def road_graph(net_path: str):
    """highway-env's road graph of a generated network, kept as long as its parsed network."""
    from caad_sim.backends.highway.network import build_road_graph

    return build_road_graph(load_network(net_path)[1])


class HighwayBackend(SumoBackend):
    name = "highway"

    def reset(self, scenario, seed, ego_size=(EGO_LENGTH, EGO_WIDTH)):
        entry = scenario.entry
        why = ENGINES[self.name].refusal(entry.scenario_type)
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
