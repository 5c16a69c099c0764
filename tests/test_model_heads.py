"""The CaAD model's driving head and its robust parts on hand-built tensors: the marginal head
drives unless switched, HiP-AD's collision re-score passes over a mode that meets a forecast, the
speed anchors hold a stop from 15 m/s, the joint loss stays finite with sigma at its floor, and a
format-1 checkpoint reads as the model it was."""

import json

import numpy as np
import pytest
import torch

from caad_sim.core.observation import POLYLINE_POINTS, ROUTE_POINTS
from caad_sim.model import checkpoint as ckpt
from caad_sim.model.config import PRESETS, ModelConfig
from caad_sim.model.features import AGENT_ATTR_FEATURES, AGENT_FRAME_FEATURES, FRAMES, MAP_ATTR_FEATURES, ego_features
from caad_sim.model.losses import caad_loss
from caad_sim.model.network import SIGMA_FLOOR, CaADPlanner, anchor_progress, chosen_plan
from caad_sim.train.imitation import fit_speed_anchors

TINY = ModelConfig(**PRESETS["tiny"]["model"])
B, T = 3, 8


def inputs(cfg: ModelConfig, speed: float = 10.0) -> dict:
    g = torch.Generator().manual_seed(0)
    A, P = cfg.max_agents, cfg.max_polylines
    ego = torch.zeros(B, ego_features(cfg.observation))
    ego[:, 0] = speed / 15.0
    agents = torch.randn(B, A, len(FRAMES), AGENT_FRAME_FEATURES, generator=g) * 0.2
    agents[..., -1] = 1.0
    return {"ego": ego, "route": torch.randn(B, ROUTE_POINTS * 3, generator=g),
            "route_prior": torch.stack([torch.arange(1, 11) * 2.0, torch.zeros(10)], -1).expand(B, 10, 2),
            "agents": agents, "agent_kind": torch.zeros(B, A, dtype=torch.long),
            "agent_valid": torch.ones(B, A, dtype=torch.bool),
            "map": torch.randn(B, P, POLYLINE_POINTS, 3, generator=g).abs(),
            "map_kind": torch.zeros(B, P, dtype=torch.long), "map_valid": torch.ones(B, P, dtype=torch.bool),
            # layout 2's inputs (a layout-1 model reads none of them)
            "agent_attr": torch.zeros(B, A, AGENT_ATTR_FEATURES), "map_attr": torch.zeros(B, P, MAP_ATTR_FEATURES),
            "junctions": torch.zeros(B, 4, 16, 3), "junction_valid": torch.zeros(B, 4, dtype=torch.bool)}


def labels(cfg: ModelConfig) -> dict:
    gt = torch.stack([torch.arange(1, T + 1) * 5.0, torch.zeros(T)], -1).expand(B, T, 2)
    return {"gt_temporal": gt, "gt_spatial": torch.stack([torch.arange(1, 11) * 2.0, torch.zeros(10)], -1).expand(B, 10, 2),
            "agent_future": torch.zeros(B, cfg.max_agents, T, 2),
            "agent_future_mask": torch.ones(B, cfg.max_agents, T, dtype=torch.bool),
            "agent_valid": torch.ones(B, cfg.max_agents, dtype=torch.bool)}


def test_the_marginal_head_drives_unless_switched():
    torch.manual_seed(0)
    net = CaADPlanner(TINY.model_copy(update={"joint": True, "collision_rescore": False})).eval()
    with torch.no_grad():
        out = net(inputs(net.cfg))
    p = chosen_plan(out, net.cfg)
    m = out["plan_logits"].argmax(-1)
    assert torch.equal(p["temporal"], out["plan_temporal"][torch.arange(B), m])
    j = chosen_plan(out, net.cfg.model_copy(update={"drive": "joint"}))
    mj = out["joint_ego_logits"].argmax(-1)
    assert torch.equal(j["temporal"], out["joint_ego_mu"][torch.arange(B), mj])
    assert not torch.allclose(p["temporal"], j["temporal"])
    with pytest.raises(ValueError, match="joint module"):
        ModelConfig(joint=False, drive="joint")


def _rescore_out(agent_x: float):
    """Two modes straight ahead, the likelier at 10 m/s (5 ... 40 m), the other at 5 m/s (2.5 ... 20 m);
    one agent forecast to stand at agent_x on the ego's line."""
    t = torch.arange(1, T + 1) * 0.5
    modes = torch.stack([torch.stack([t * v, torch.zeros(T)], -1) for v in (10.0, 5.0)])[None]
    futures = torch.tensor([agent_x, 0.0]).expand(1, 1, 1, T, 2).clone()
    return {"plan_temporal": modes, "plan_spatial": torch.zeros(1, 2, 10, 2), "plan_logits": torch.tensor([[2.0, 1.0]]),
            "agent_traj": futures, "agent_logits": torch.zeros(1, 1, 1), "agent_ahead": torch.tensor([[True]])}


def test_the_collision_rescore_passes_over_a_mode_that_meets_a_forecast():
    cfg = TINY.model_copy(update={"collision_rescore": True})
    out = _rescore_out(35.0)  # only the fast mode gets there (at 3.5 s)
    assert chosen_plan(out, cfg)["mode"].tolist() == [1]
    assert chosen_plan(out, cfg.model_copy(update={"collision_rescore": False}))["mode"].tolist() == [0]
    out["agent_ahead"] = torch.tensor([[False]])  # an agent behind the ego is not the ego's to avoid
    assert chosen_plan(out, cfg)["mode"].tolist() == [0]
    assert chosen_plan(_rescore_out(10.0), cfg)["mode"].tolist() == [0]  # both meet it: the scores decide


def test_the_box_test_sees_a_crossing_car_the_centre_test_misses_and_not_the_oncoming_lane():
    """The ego at 8 m/s straight on; a car crossing from the right, forecast 2.6 m to the ego's side
    of its centre when the ego passes (the boxes overlap, the centres are 2.6 m apart); an oncoming
    car 3.5 m to the left in its own lane (no overlap)."""
    cfg = TINY.model_copy(update={"collision_rescore": True, "collision_test": "box"})
    t = torch.arange(1, T + 1) * 0.5
    fast, slow = torch.stack([8.0 * t, torch.zeros(T)], -1), torch.stack([3.0 * t, torch.zeros(T)], -1)
    crossing = torch.stack([torch.full((T,), 16.0), -2.6 + 4.0 * (t - 2.0)], -1)  # at (16, -2.6) at 2 s
    oncoming = torch.stack([40.0 - 8.0 * t, torch.full((T,), 3.5)], -1)
    for futures, now, hit_box in ((crossing, [16.0, -10.6, 0.0, 1.0], True), (oncoming, [40.0, 3.5, -1.0, 0.0], False)):
        out = {"plan_temporal": torch.stack([fast, slow])[None], "plan_spatial": torch.zeros(1, 2, 10, 2),
               "plan_logits": torch.tensor([[2.0, 1.0]]), "agent_traj": futures.expand(1, 1, 1, T, 2).clone(),
               "agent_logits": torch.zeros(1, 1, 1), "agent_ahead": torch.tensor([[True]]),
               "agent_now": torch.tensor([[now + [4.8, 1.9]]])}
        assert chosen_plan(out, cfg)["mode"].tolist() == [1 if hit_box else 0]
        assert chosen_plan(out, cfg.model_copy(update={"collision_test": "centre"}))["mode"].tolist() == [0]


def test_the_box_test_agrees_with_shapely_on_random_boxes():
    import shapely

    from caad_sim import EGO_LENGTH, EGO_WIDTH
    from caad_sim.model.network import box_collisions

    g = torch.Generator().manual_seed(3)
    n = 400
    ego_step = torch.randn(n, 1, 1, 2, generator=g) * 3.0  # one step: its direction is the ego's heading
    start = torch.randn(n, 1, 2, generator=g) * 4.0
    heading0 = torch.rand(n, 1, generator=g) * 2 * np.pi
    agent_step = torch.randn(n, 1, 1, 2, generator=g) * 2.0
    size = 1.0 + 4.0 * torch.rand(n, 1, 2, generator=g)
    now = torch.cat([start, heading0.cos()[..., None], heading0.sin()[..., None], size], -1)
    fut = start[:, :, None] + agent_step
    got = box_collisions(ego_step.double(), fut.double(), torch.ones(n, 1, dtype=torch.bool), now.double())[:, 0]

    def box(c, u, length, width):
        d, w = u * length / 2, np.array([-u[1], u[0]]) * width / 2
        return shapely.Polygon([c + d + w, c + d - w, c - d - w, c - d + w])

    for i in range(n):
        e = ego_step[i, 0, 0].numpy()
        a, st = fut[i, 0, 0].numpy(), agent_step[i, 0, 0].numpy()
        ua = st / np.linalg.norm(st) if np.linalg.norm(st) > 0.05 else now[i, 0, 2:4].numpy()
        want = box(e, e / np.linalg.norm(e), EGO_LENGTH, EGO_WIDTH).intersects(box(a, ua, *size[i, 0].numpy()))
        assert bool(got[i]) == want, i
    assert 0.1 < got.double().mean() < 0.9  # both outcomes are exercised


def test_the_speed_anchors_hold_a_stop_from_15_mps_and_the_expert_s_profiles():
    rng = np.random.default_rng(0)
    speed = rng.uniform(0, 15, 400)
    t = np.arange(1, T + 1) * 0.5
    gt = np.stack([np.stack([v * t, np.zeros(T)], -1) for v in speed])  # the expert keeps its speed
    anchors = torch.from_numpy(fit_speed_anchors(gt, speed, 6, seed=0))
    prog = anchor_progress(anchors, torch.tensor([15.0]))[0]  # (M, T) metres
    stops = (prog[:, -1] - prog[:, -2] < 1e-6) & (prog[:, -1] < 15.0 * 4 / 2)
    assert stops.any(), prog
    keeps = (prog - torch.from_numpy(15.0 * t)).abs().amax(-1) < 1.0
    assert keeps.any()  # the expert's own constant speed is a mode too


def test_the_joint_loss_stays_finite_with_sigma_at_its_floor():
    cfg = TINY.model_copy(update={"joint": True})
    torch.manual_seed(0)
    net = CaADPlanner(cfg)
    with torch.no_grad():  # drive the sigma outputs far below the floor
        net.joint_ego_head[-1].bias[-1 - 2 * T : -1] = -1e4
    out = net(inputs(cfg))
    assert torch.allclose(out["joint_ego_log_sigma"].exp(), torch.tensor(SIGMA_FLOOR), atol=1e-6)
    loss, parts = caad_loss(out, {**inputs(cfg), **labels(cfg)}, cfg)
    loss.backward()
    assert torch.isfinite(loss) and all(np.isfinite(v) for v in parts.values())
    assert all(torch.isfinite(p.grad).all() for p in net.parameters() if p.grad is not None)


def test_a_format_1_checkpoint_reads_as_the_model_it_was(tmp_path):
    ckpt.save(tmp_path, CaADPlanner(TINY.model_copy(update={"anchors": "progress"})), {})
    doc = json.loads((tmp_path / ckpt.CONFIG).read_text())
    for k in ("drive", "anchors", "joint_loss", "collision_rescore"):
        doc["model"].pop(k)
    (tmp_path / ckpt.CONFIG).write_text(json.dumps({**doc, "format_version": 1}))
    m = ckpt.read_config(tmp_path).model
    assert (m.drive, m.anchors, m.joint_loss, m.collision_rescore) == ("joint", "progress", "wta-nll", False)
