"""The expert's plan is what it drives: its chosen mode (the label `caad-sim collect` writes for
imitation) waits where it waits for a gap in a blind flow, and goes when it goes."""

import numpy as np
import pytest

from caad_sim.backends.sumo import SumoBackend
from caad_sim.core.observer import EpisodeObserver
from caad_sim.core.policy import TEMPORAL_DT
from caad_sim.policies.registry import make_policy
from caad_sim.runner.episode import run_episode
from caad_sim.scenario.spec import load_route_set

pytestmark = [pytest.mark.slow, pytest.mark.engine]


class Plans(EpisodeObserver):
    def __init__(self):
        self.rows = []  # (speed, label's 4 s progress, speed 2 s later)

    def on_plan(self, scene, plan):
        if plan is not None and plan.modes is not None and plan.selected_mode is not None:
            label = np.asarray(plan.modes)[plan.selected_mode]
            self.rows.append((scene.step, float(scene.ego.speed), float(np.linalg.norm(label[-1]))))


def test_the_experts_label_waits_while_it_waits_for_a_gap():
    entry = {e.id: e for e in load_route_set("mini54").routes}["2084"]  # a left turn across a blind flow
    obs = Plans()
    run_episode(entry, make_policy("expert"), SumoBackend(), observer=obs, max_steps=400)  # it waits from ~12 s
    steps = np.array([r[0] for r in obs.rows])
    speed = np.array([r[1] for r in obs.rows])
    reach = np.array([r[2] for r in obs.rows])
    # standing still for the next 2 s (it waited there): the label's 4 s must not run off at speed
    later = np.interp(steps + 20, steps, speed, right=np.nan)
    waiting = (speed < 0.1) & (later < 0.1)
    assert waiting.sum() > 50  # the route makes it wait
    assert np.median(reach[waiting]) < 2.0, np.percentile(reach[waiting], [50, 90])


class Braking:
    """Records the expert's commands beside the plans it returns with them, by wrapping its act()."""

    def __init__(self, policy):
        self.policy, self.rows = policy, []  # (speed, commanded accel, the plan's 0.5 s waypoint ahead)
        act = policy.act

        def recorded(obs, world):
            control = act(obs, world)
            self.rows.append((float(world.scene.ego.speed), control.accel, float(control.plan.temporal[0][0])))
            return control

        policy.act = recorded


def test_the_experts_plan_brakes_in_full_where_it_brakes_in_full():
    # on this pass every proposal collides for a moment (an oncoming car fills the gap): the expert
    # brakes at 8 m/s^2, and the plan a student imitates (and expert-plan drives) must say so,
    # not carry the gentler speed of the proposal that collides latest
    entry = {e.id: e for e in load_route_set("mini54").routes}["2668"]
    policy = make_policy("expert")
    rec = Braking(policy)
    run_episode(entry, policy, SumoBackend(), max_steps=120)
    rows = np.array(rec.rows)
    full = (rows[:, 1] <= -policy.model.params.max_decel + 1e-9) & (rows[:, 0] > 1.5)
    assert full.sum() >= 3
    # 0.5 s of a full stop through the 0.2 s actuator lag averages over 4 m/s^2 at these speeds
    implied = 2.0 * (rows[full, 0] * TEMPORAL_DT - rows[full, 2]) / TEMPORAL_DT**2
    assert np.all(implied > 4.0), implied
