"""gymnasium registration of `caad_sim/Route-v0`.

Importing caad_sim registers nothing; importing this module registers the id (the entry point is
a string, so gymnasium loads the environment only when it is made):

    import gymnasium as gym
    env = gym.make("caad_sim.envs:caad_sim/Route-v0", routes="smoke", route_id="1773", backend="sumo")
"""

import gymnasium as gym

ENV_ID = "caad_sim/Route-v0"

if ENV_ID not in gym.registry:
    gym.register(id=ENV_ID, entry_point="caad_sim.envs.route_env:RouteEnv")
