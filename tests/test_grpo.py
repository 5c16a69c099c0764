"""GRPO post-training (caad_sim/train/grpo/): the truncated advantage and the clipped objective on
hand-computed groups, the correlated noise's density, the reward of rollouts in an Observation's
frame (a red light, progress against the expert), and GRPO steps on a tiny model: they raise the
mean reward of its samples on a fixed batch, and move the mode choice off the modes that run a red
light."""

import numpy as np
import pytest
import torch

from caad_sim.core.observation import HISTORY_STEPS, MAX_AGENTS, MAX_POLYLINES, POLYLINE_POINTS, ROUTE_POINTS
from caad_sim.core.types import AGENT_KINDS, LANE_KINDS
from caad_sim.metrics.pdms import PDMParams
from caad_sim.model.config import PRESETS, TrainConfig
from caad_sim.model.network import CaADPlanner
from caad_sim.train.grpo import (
    RewardCache,
    RLConfig,
    clipped_objective,
    correlated_logp,
    grpo_step,
    rollout_rewards,
    row_map,
    time_correlation,
    truncated_advantages,
)
from caad_sim.train.imitation import build_tensors


def test_truncated_advantage_of_a_hand_computed_group():
    r = torch.tensor([[1.0, 2.0, 3.0, 4.0]])
    std = np.std([1, 2, 3, 4], ddof=1)  # 1.2910
    a = truncated_advantages(r, torch.tensor([[False, False, False, False]]))
    np.testing.assert_allclose(a[0].numpy(), [0.0, 0.0, 0.5 / (std + 1e-4), 1.5 / (std + 1e-4)], rtol=1e-6)
    hit = truncated_advantages(r, torch.tensor([[False, False, False, True]]))  # the best one collided
    np.testing.assert_allclose(hit[0].numpy(), [0.0, 0.0, 0.5 / (std + 1e-4), -1.0], rtol=1e-6)
    same = truncated_advantages(torch.full((1, 4), 0.7), torch.zeros(1, 4, dtype=torch.bool))
    assert torch.equal(same, torch.zeros(1, 4))  # a group of ties teaches nothing


def test_clipped_objective_of_hand_computed_ratios():
    eps = 0.2
    logp_old = torch.zeros(4)
    ratio = torch.tensor([1.5, 0.5, 1.1, 0.5])
    adv = torch.tensor([1.0, -1.0, 2.0, 1.0])
    logp = ratio.log().requires_grad_()
    loss = clipped_objective(logp, logp_old, adv, eps)
    # min(r A, clip(r) A): 1.2 (clipped), -0.8 (clipped), 2.2, 0.5
    assert float(loss.detach()) == pytest.approx(-(1.2 - 0.8 + 2.2 + 0.5) / 4)
    loss.backward()
    # the clipped terms carry no gradient; the others d(r A)/d logp = r A / 4
    np.testing.assert_allclose(logp.grad.numpy(), [0.0, 0.0, -1.1 * 2.0 / 4, -0.5 * 1.0 / 4], rtol=1e-6)


def test_the_log_likelihood_of_independent_and_of_correlated_noise():
    mu, sigma = torch.zeros(8, 2), torch.full((8, 2), 2.0)
    x = torch.ones(8, 2)
    _, eye = time_correlation(8, 0.5, 0.0)
    want = 16 * (-0.5 * 0.25 - np.log(2.0) - 0.5 * np.log(2 * np.pi))
    assert float(correlated_logp(x, mu, sigma, eye)) == pytest.approx(want, rel=1e-6)
    chol, chol_inv = time_correlation(8, 0.5, 1.0)
    cov = 4.0 * (chol @ chol.T).double()  # sigma 2 m at every step, correlated over 1 s
    assert torch.allclose(torch.diagonal(cov), torch.full((8,), 4.0, dtype=torch.float64), atol=1e-4)
    x = torch.randn(8, 2, generator=torch.Generator().manual_seed(1))
    mvn = torch.distributions.MultivariateNormal(torch.zeros(8, dtype=torch.float64), covariance_matrix=cov)
    ref = float(mvn.log_prob(x[:, 0].double()) + mvn.log_prob(x[:, 1].double()))  # the two coordinates apart
    assert float(correlated_logp(x, mu, sigma, chol_inv)) == pytest.approx(ref, rel=1e-4)


def columns(n: int, speed: float = 8.0, agent_at: float | None = None) -> dict:
    """Observation columns of n identical rows: a straight road (our lane and the oncoming one),
    the route along our lane, the ego at `speed`, and optionally a stopped car `agent_at` m ahead."""
    xs = np.linspace(-20.0, 80.0, POLYLINE_POINTS)
    polys = np.zeros((n, MAX_POLYLINES, POLYLINE_POINTS, 2), dtype=np.float32)
    mask = np.zeros((n, MAX_POLYLINES, POLYLINE_POINTS), dtype=bool)
    kind = np.full((n, MAX_POLYLINES), -1, dtype=np.int8)
    polys[:, 0, :, 0], polys[:, 1, :, 0], polys[:, 1, :, 1] = xs, xs[::-1], 3.5
    mask[:, :2] = True
    kind[:, :2] = LANE_KINDS.index("driving")
    route = np.zeros((n, ROUTE_POINTS, 2), dtype=np.float32)
    route[:, :, 0] = np.arange(ROUTE_POINTS) * 2.0
    agents = np.zeros((n, MAX_AGENTS, HISTORY_STEPS, 7), dtype=np.float32)
    amask = np.zeros((n, MAX_AGENTS, HISTORY_STEPS), dtype=bool)
    akind = np.full((n, MAX_AGENTS), -1, dtype=np.int8)
    fut = np.zeros((n, MAX_AGENTS, 8, 2), dtype=np.float32)
    fmask = np.zeros((n, MAX_AGENTS, 8), dtype=bool)
    if agent_at is not None:
        agents[:, 0, :] = [agent_at, 0.0, 1.0, 0.0, 0.0, 4.8, 1.9]
        amask[:, 0] = True
        akind[:, 0] = AGENT_KINDS.index("car")
        fut[:, 0, :, 0], fmask[:, 0] = agent_at, True
    gt = np.stack([np.arange(1, 9) * 0.5 * speed, np.zeros(8)], -1)
    return {
        "ego_status": np.tile(np.array([speed, 0, 0, 0, 0, 13.9], dtype=np.float32), (n, 1)),
        "command": np.zeros(n, dtype=np.int8), "target_point": np.tile(np.float32([40.0, 0.0]), (n, 1)),
        "route": route, "route_mask": np.ones((n, ROUTE_POINTS), dtype=bool), "agents": agents, "agents_mask": amask,
        "agents_kind": akind, "map_polylines": polys, "map_mask": mask, "map_kind": kind,
        "traffic_light": np.zeros(n, dtype=np.int8), "stop_kind": np.zeros(n, dtype=np.int8),
        "stop_distance": np.full(n, -1.0, dtype=np.float32), "step": np.arange(n, dtype=np.int32),
        "gt_temporal": np.tile(gt, (n, 1, 1)).astype(np.float32),
        "gt_spatial": np.tile(np.stack([np.arange(1, 11) * 2.0, np.zeros(10)], -1), (n, 1, 1)).astype(np.float32),
        "agent_future": fut, "agent_future_mask": fmask,
    }


def test_the_reward_prefers_keeping_the_lane_and_flags_driving_into_a_car():
    cols = columns(1, speed=8.0, agent_at=30.0)
    m, p = row_map(cols, 0), PDMParams()
    t = np.arange(1, 9) * 0.5
    straight = np.stack([8.0 * t, np.zeros(8)], -1)  # reaches the parked car at 30 m
    stop = np.stack([np.minimum(8.0 * t - t * t, 16.0), np.zeros(8)], -1)  # brakes at 2 m/s^2, short of it
    off_road = np.stack([stop[:, 0], -np.minimum(1.2 * t, 1.2)], -1)  # the same stop, half over the road's edge
    r, hit = rollout_rewards(np.stack([straight, stop, off_road])[None], cols["agent_future"][0][None],
                             cols["agent_future_mask"][0][None], cols, 0, m, p)
    r, hit = r[0], hit[0]
    assert hit.tolist() == [True, False, False]
    assert r[0] == 0.0 and r[1] > r[2] > 0.0  # a crash scores nothing; half the box off the road costs
    # two modes in one call: in the second the car has moved away, so the same rollout is safe there
    gone = cols["agent_future"][0].copy()
    gone[0, :, 1] = 20.0
    two, hit2 = rollout_rewards(np.stack([straight[None], straight[None]]), np.stack([cols["agent_future"][0], gone]),
                                np.stack([cols["agent_future_mask"][0]] * 2), cols, 0, m, p)
    assert hit2[:, 0].tolist() == [True, False] and two[0, 0] == 0.0 and two[1, 0] > 0.0


def tiny_model(joint: bool = True) -> CaADPlanner:
    cfg = TrainConfig.model_validate(PRESETS["tiny"]).model
    torch.set_num_threads(1)  # a worker of the test run: one core
    torch.manual_seed(0)
    # the layout-1 model these hand-built columns are for (a layout-2 model also reads the agents'
    # and lanes' attributes, the junctions and the right of way, which they do not hold)
    return CaADPlanner(cfg.model_copy(update={"joint": joint, "observation": 1}))


@pytest.mark.parametrize("joint", [True, False])  # CaAD (Model E) and the marginal alignment (Model A)
def test_a_grpo_step_raises_the_mean_reward_of_its_samples_on_a_fixed_batch(joint):
    model = tiny_model(joint)
    cols = columns(4)
    x = build_tensors(cols, model.cfg)
    rows = np.arange(4)
    cfg = RLConfig(lr=2e-3, il_weight=0.0, group_size=48, inner_epochs=2, sigma_floor=0.5, base_sigma=0.5)
    target = np.array([30.0, 0.0])

    def reward(rollouts, modes, b, out):  # closer to 30 m ahead is better; ending left of the lane is a crash
        end = rollouts[:, -1]
        return -np.linalg.norm(end - target, axis=-1) / 10.0, end[:, 1] > 2.0

    opt = torch.optim.Adam(model.parameters(), lr=cfg.lr)

    def mean_reward(seed):
        gen = torch.Generator().manual_seed(seed)
        return grpo_step(model, torch.optim.SGD(model.parameters(), lr=0.0), x, rows, RewardCache(cols), cfg, gen,
                         reward_fn=reward)["reward"]

    before = mean_reward(123)
    gen = torch.Generator().manual_seed(0)
    for _ in range(15):
        grpo_step(model, opt, x, rows, RewardCache(cols), cfg, gen, reward_fn=reward)
    after = mean_reward(123)  # the same noise draws as `before`
    assert after > before + 0.3, (before, after)


def red_light(cols: dict, at: float = 14.0, state: str = "red") -> dict:
    from caad_sim.core.observation import LIGHT_STATES, STOP_KINDS

    cols["traffic_light"][:] = LIGHT_STATES.index(state)
    cols["stop_kind"][:] = STOP_KINDS.index("traffic_light")
    cols["stop_distance"][:] = at
    return cols


def test_the_reward_knows_a_red_light_and_measures_progress_against_the_expert():
    t = np.arange(1, 9) * 0.5
    cruise = np.stack([8.0 * t, np.zeros(8)], -1)  # 32 m in 4 s, through a stop line 14 m ahead
    stop = np.stack([np.where(t < 2.0, 8.0 * t - 2.0 * t * t, 8.0), np.zeros(8)], -1)  # brakes at 4 m/s^2: 8 m
    p = PDMParams()
    for state, runs_red in (("red", True), ("green", False)):
        cols = red_light(columns(1, speed=8.0), state=state)
        r, bad = rollout_rewards(np.stack([cruise, stop])[None], cols["agent_future"][0][None],
                                 cols["agent_future_mask"][0][None], cols, 0, row_map(cols, 0), p)
        assert bad[0].tolist() == [runs_red, False], state
        assert (r[0, 0] == 0.0) == runs_red and r[0, 1] > 0.0
    # EP against the expert's logged plan: driving faster than the expert (here 16 m in 4 s) earns no more
    cols = columns(1, speed=4.0)
    cols["gt_temporal"][0] = np.stack([4.0 * t, np.zeros(8)], -1)
    fast, slow = cruise, np.stack([2.0 * t, np.zeros(8)], -1)
    m = row_map(cols, 0)
    from caad_sim.train.grpo.reward import expert_progress

    assert expert_progress(cols, 0, m) == pytest.approx(16.0, abs=0.1)
    r, _ = rollout_rewards(np.stack([fast, cols["gt_temporal"][0], slow])[None], cols["agent_future"][0][None],
                           cols["agent_future_mask"][0][None], cols, 0, m, p)
    assert r[0, 2] < r[0, 1]  # half the expert's progress costs
    assert r[0, 0] <= r[0, 1] + 0.05  # twice the expert's progress gains nothing (its comfort may differ)


def test_grpo_moves_the_mode_choice_off_the_modes_that_run_a_red_light():
    """A tiny marginal model whose six modes are its speed anchors along the route, from full braking
    to accelerating, at 8 m/s before a stop line 14 m ahead: some cross it and some stop short.
    GRPO on the real reward, without the imitation loss and with only the mode classifier free to
    learn (the plans stay as they are), trained once with the light red and once green from the same
    start: the red light lowers the probability of the modes that cross the line."""
    from caad_sim.train.grpo.reward import ran_red_light

    ROWS = 1  # noqa: N806 (every sample is driven by the tracker, a few ms each)

    def trained(state):
        model = tiny_model(joint=False)
        with torch.no_grad():  # the speed anchors as fitted ones would be: m/s^2 over each 0.5 s of the horizon
            model.plan_anchors.copy_(torch.tensor([-6.0, -3.0, -1.0, 0.0, 1.0, 2.0])[:, None].expand(6, 8))
        head = model.plan_head[2]  # its last output is the mode's logit, the others the plan
        with torch.no_grad():  # no residuals: each mode's plan is its anchor's speed profile along the route
            head.weight[:-1] = 0.0
            head.bias[:-1] = 0.0
        for q in model.parameters():
            q.requires_grad_(False)
        for q in (head.weight, head.bias):
            q.requires_grad_(True)
            q.register_hook(lambda g: torch.cat([torch.zeros_like(g[:-1]), g[-1:]]))
        cols = red_light(columns(ROWS, speed=8.0), state=state)
        x = build_tensors(cols, model.cfg)
        cache = RewardCache(cols)
        with torch.no_grad():
            plans = model(x)["plan_temporal"].double().numpy()
        cfg = RLConfig(lr=3e-2, il_weight=0.0, group_size=16, inner_epochs=2, base_sigma=0.3)
        opt = torch.optim.Adam([head.weight, head.bias], lr=cfg.lr)
        gen = torch.Generator().manual_seed(0)
        for _ in range(10):
            grpo_step(model, opt, x, np.arange(ROWS), cache, cfg, gen, params=PDMParams())
        with torch.no_grad():
            out = model(x)
        assert np.allclose(out["plan_temporal"].double().numpy(), plans)  # only the choice among them moved
        return plans, out["plan_logits"].softmax(-1).numpy()

    plans, on_red = trained("red")
    _, on_green = trained("green")
    cols = red_light(columns(ROWS, speed=8.0))
    crossing = np.stack([ran_red_light(plans[b], cols, b, row_map(cols, b)) for b in range(ROWS)])  # (B, M)
    assert crossing.any(1).all() and (~crossing).any(1).all()  # some modes cross the line, some stop short
    red, green = float((on_red * crossing).sum(1).mean()), float((on_green * crossing).sum(1).mean())
    assert red < green - 0.1, (red, green)


def test_the_reward_knows_a_stop_sign_as_runningstop_counts_it():
    """A stop sign 11 m ahead at 8 m/s: cruising through it and rolling through it at 3 m/s are
    infractions; braking to a stand short of the line, waiting and then creeping over it is not."""
    from caad_sim.core.observation import STOP_KINDS

    t = np.arange(1, 9) * 0.5
    cruise = np.stack([8.0 * t, np.zeros(8)], -1)
    roll = np.stack([3.0 * t, np.zeros(8)], -1)  # 12 m in 4 s: the front passes the line, never below 0.1 m/s
    brake = np.where(t <= 2.0, 8.0 * t - 2.0 * t * t, 8.0)  # at 4 m/s^2 to a stand at 8 m by 2 s
    go = np.where(t > 2.5, 8.0 + (t - 2.5) ** 2, brake)  # stand to 2.5 s, then 2 m/s^2: 2.25 m more by 4 s
    stop_and_go = np.stack([go, np.zeros(8)], -1)
    cols = columns(1, speed=8.0)
    cols["stop_kind"][:], cols["stop_distance"][:] = STOP_KINDS.index("stop_sign"), 11.0
    r, bad = rollout_rewards(np.stack([cruise, roll, stop_and_go])[None], cols["agent_future"][0][None],
                             cols["agent_future_mask"][0][None], cols, 0, row_map(cols, 0), PDMParams())
    assert bad[0].tolist() == [True, True, False]
    assert r[0, 0] == 0.0 and r[0, 1] == 0.0 and r[0, 2] > 0.0
    cols["stop_kind"][:] = STOP_KINDS.index("traffic_light")  # a light's line (green here) asks no stop
    _, bad = rollout_rewards(np.stack([cruise, roll, stop_and_go])[None], cols["agent_future"][0][None],
                             cols["agent_future_mask"][0][None], cols, 0, row_map(cols, 0), PDMParams())
    assert not bad.any()


def test_the_rows_junction_areas_are_drivable_in_the_reward():
    """A left turn across a junction square where the row's lanes only run straight: off the
    drivable area without the junction's outline, on it with the outline."""
    from caad_sim.core.observation import JUNCTION_POINTS, MAX_JUNCTIONS
    from caad_sim.metrics.pdms import EgoTrajectories, ego_areas

    cols = columns(1, speed=5.0)
    square = np.array([[5.0, -5.0], [25.0, -5.0], [25.0, 15.0], [5.0, 15.0]])
    k = np.linspace(0, 4, JUNCTION_POINTS, endpoint=False)
    outline = square[k.astype(int)] + (k % 1)[:, None] * (np.roll(square, -1, 0)[k.astype(int)] - square[k.astype(int)])
    ang = np.linspace(0.0, np.pi / 2, 41)
    x, y = 10.0 + 8.0 * np.sin(ang), 8.0 * (1 - np.cos(ang))  # a quarter circle inside the square
    ego = EgoTrajectories(x[None], y[None], ang[None], np.full((1, 41), 5.0), np.zeros((1, 41)))
    without = ego_areas(ego, row_map(cols, 0)).non_drivable
    cols["junctions"] = np.zeros((1, MAX_JUNCTIONS, JUNCTION_POINTS, 2))
    cols["junctions"][0, 0], cols["junctions_mask"] = outline, np.eye(1, MAX_JUNCTIONS, dtype=bool)
    m = row_map(cols, 0)
    assert bool(without.any()) and not bool(ego_areas(ego, m).non_drivable.any())
    assert bool(ego_areas(ego, m).in_intersection.any())
