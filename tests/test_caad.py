"""The CaAD reference planner: its losses against hand-computed values, the interaction set and
the ego-centric assignment on hand-built scenes, training that lowers the loss and is the same for a
seed, checkpoints refused for each thing that can be wrong with them, plans reproduced bit for bit
after a save and reload, a process's cache of loaded checkpoints keyed by their content, the adapter in worker processes, and a caad run's Rerun recording."""

import dataclasses
import json
import math
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch
from recordings import rows
from safetensors.torch import load_file, save_file

from caad_sim.cli.main import main
from caad_sim.core.errors import SpecError
from caad_sim.core.observation import OBSERVATION_VERSION, Observation
from caad_sim.model import checkpoint as ckpt
from caad_sim.model import policy as caad
from caad_sim.model.config import PRESETS, ModelConfig
from caad_sim.model.losses import caad_loss, ego_centric_mode, focal_loss, gaussian_nll, interaction_set
from caad_sim.model.network import chosen_plan, progress_of
from caad_sim.model.policy import CaADPolicy, shipped_checkpoint
from caad_sim.runner.executor import run_routes
from caad_sim.scenario.spec import load_route_set
from caad_sim.train.collect import CollectSettings, collect
from caad_sim.train.data import load_dataset
from caad_sim.train.imitation import build_tensors, train
from caad_sim.viz.recorder import RERUN, rrd_name

pytestmark = [pytest.mark.slow, pytest.mark.engine]  # tiers: docs/testing.md

REPO = Path(__file__).resolve().parents[1]
SMOKE = load_route_set("smoke")
TINY = ModelConfig(**PRESETS["tiny"]["model"])


@pytest.fixture(scope="module")
def collected(tmp_path_factory):
    """Two real training routes driven by the expert, with control noise."""
    rs = load_route_set("train")
    few = dataclasses.replace(rs, routes=tuple(r for r in rs.routes if r.id in ("train_Accident_0", "train_ParkingExit_1")))
    out = tmp_path_factory.mktemp("data") / "d"
    collect(few, str(out), CollectSettings(), jobs=2, progress=False)
    return out


@pytest.fixture(scope="module")
def tiny_ckpt(collected, tmp_path_factory):
    out = tmp_path_factory.mktemp("ckpt") / "tiny"
    train([str(collected)], "tiny", str(out), progress=False)
    return out


# ------------------------------------------------------------------ losses, by hand

def test_focal_loss_matches_hand_values():
    logits = torch.tensor([[0.0, math.log(3.0)], [0.0, math.log(3.0)]])  # p = (0.25, 0.75)
    got = focal_loss(logits, torch.tensor([1, 0]), gamma=2.0)
    want = torch.tensor([-(0.25**2) * math.log(0.75), -(0.75**2) * math.log(0.25)])
    assert torch.allclose(got, want, atol=1e-6)
    assert torch.allclose(focal_loss(logits, torch.tensor([1, 0]), 0.0), torch.tensor([-math.log(0.75), -math.log(0.25)]))


def test_gaussian_nll_matches_hand_value():
    got = gaussian_nll(torch.tensor(1.0), torch.tensor(math.log(2.0)), torch.tensor(3.0))
    assert float(got) == pytest.approx(0.5 + math.log(2.0) + 0.5 * math.log(2 * math.pi), abs=1e-6)


# ------------------------------------------------------------------ selection and assignment

T = 8
EGO_PATH = torch.tensor([[[2.0 * (k + 1), 0.0] for k in range(10)]])  # straight ahead, 20 m
EGO_TRAJ = torch.tensor([[[1.0 * (k + 1), 0.0] for k in range(T)]])  # 2 m/s: at x = 1..8 m


def _agents():
    cross = torch.stack([torch.full((T,), 10.0), torch.linspace(6.0, -6.0, T)], -1)  # crosses x = 10 m
    parallel = torch.stack([torch.linspace(0, 14, T), torch.full((T,), 6.0)], -1)  # next lane over
    meet = torch.stack([torch.linspace(8.0, 1.5, T), torch.full((T,), 0.5)], -1)  # oncoming, meets the ego
    traj = torch.stack([cross, parallel, meet, cross])[None, :, None]  # (1, 4, K=1, T, 2)
    return traj, torch.tensor([[True, True, True, False]])  # the 4th slot is empty


def test_interaction_set_by_the_spatial_and_the_temporal_cue():
    traj, valid = _agents()
    spatial = interaction_set(traj, valid, EGO_PATH, EGO_TRAJ, "spatial", 2.5)
    temporal = interaction_set(traj, valid, EGO_PATH, EGO_TRAJ, "temporal", 2.5)
    # the crossing agent is on the ego's path but never there when the ego is: only the path sees it
    assert spatial.tolist() == [[True, False, True, False]]
    assert temporal.tolist() == [[False, False, True, False]]


def _joint_out(agent_modes_err):
    """A hand-built output: 2 scene modes; mode 1 is the ego's; per agent, per mode, an offset."""
    gt = EGO_TRAJ
    B, A, M = 1, 2, 2
    fut = torch.zeros(B, A, T, 2)
    out = {
        "plan_temporal": gt[:, None].repeat(1, 2, 1, 1), "plan_spatial": EGO_PATH[:, None].repeat(1, 2, 1, 1),
        "plan_logits": torch.zeros(B, 2), "plan_anchors": torch.stack([progress_of(gt[0]), 2 * progress_of(gt[0])])[None],
        "joint_anchors": torch.stack([2 * progress_of(gt[0]), progress_of(gt[0])])[None],  # the expert's is mode 1
        "agent_traj": torch.stack([torch.stack([EGO_TRAJ[0] * 0 + torch.tensor([4.0, 0.5])]),
                                   torch.stack([EGO_TRAJ[0] * 0 + torch.tensor([4.0, 30.0])])])[None],
        "agent_logits": torch.zeros(B, A, 1),
        "joint_ego_mu": torch.stack([gt[0] + 3.0, gt[0]])[None], "joint_ego_log_sigma": torch.zeros(B, M, T, 2),
        "joint_ego_spatial": EGO_PATH[:, None].repeat(1, M, 1, 1), "joint_ego_logits": torch.zeros(B, M),
        "joint_agent_traj": torch.tensor(agent_modes_err, dtype=torch.float32)[None, :, :, None, None].expand(B, A, M, T, 2).clone(),
        "joint_agent_logits": torch.zeros(B, A, M),
    }
    batch = {"gt_temporal": gt, "gt_spatial": EGO_PATH, "agent_future": fut, "agent_future_mask": torch.ones(B, A, T, dtype=torch.bool),
             "agent_valid": torch.tensor([[True, True]])}
    return out, batch


def test_ego_centric_assignment_supervises_selected_agents_at_the_ego_mode():
    # agent 0 sits on the ego's path (selected) and is best in mode 0; agent 1 is far (not selected)
    # and best in mode 1. Offsets are per coordinate, so the L1 error per step is 2 * offset.
    out, batch = _joint_out([[0.0, 1.0], [2.0, 0.5]])
    assert ego_centric_mode(out["joint_ego_mu"], batch["gt_temporal"]).tolist() == [1]
    cfg = ModelConfig(**{**PRESETS["tiny"]["model"], "joint": True, "ego_centric": True, "joint_loss": "wta-nll"})
    _, parts = caad_loss(out, batch, cfg)
    # the robust loss assigns m* by the speed anchors (mode 1 holds the expert's progress): the same mode here
    assert caad_loss(out, batch, cfg.model_copy(update={"joint_loss": "robust"}))[1]["joint_agent_reg"] == pytest.approx(1.5)
    assert parts["selected_agents"] == 1.0
    # agent 0 at m* = 1 (error 2 * 1.0), agent 1 at its own best mode 1 (2 * 0.5): mean 1.5
    assert parts["joint_agent_reg"] == pytest.approx((2.0 + 1.0) / 2)
    # without ego-centric assignment the mode is the best for ego + selected agents together:
    # mode 0 costs 3*sqrt(2) (ego) + 0, mode 1 costs 0 + sqrt(2): still mode 1 here ...
    _, conv = caad_loss(out, batch, cfg.model_copy(update={"ego_centric": False}))
    assert conv["joint_agent_reg"] == pytest.approx(1.5)
    # ... but when the selected agent is far off in mode 1, the conventional rule moves to mode 0
    out2, batch2 = _joint_out([[0.0, 9.0], [2.0, 0.5]])
    _, ego_c = caad_loss(out2, batch2, cfg)
    _, conv2 = caad_loss(out2, batch2, cfg.model_copy(update={"ego_centric": False}))
    assert ego_c["joint_agent_reg"] == pytest.approx((18.0 + 1.0) / 2)  # agent 0 still at the ego's mode
    assert conv2["joint_agent_reg"] == pytest.approx((0.0 + 1.0) / 2)  # agent 0 at mode 0, where it is exact


# ------------------------------------------------------------------ training

def test_a_tiny_model_lowers_its_loss_on_real_data(collected):
    cols, _, _ = load_dataset([collected])
    x = build_tensors(cols, TINY)
    torch.manual_seed(0)
    from caad_sim.model.network import CaADPlanner

    net = CaADPlanner(TINY)
    opt = torch.optim.AdamW(net.parameters(), lr=3e-3)
    batch = {k: v[:32] for k, v in x.items()}
    losses = []
    for _ in range(60):
        loss, _ = caad_loss(net(batch), batch, TINY)
        opt.zero_grad()
        loss.backward()
        opt.step()
        losses.append(float(loss.detach()))
    assert losses[-1] < 0.5 * losses[0]


def test_training_is_the_same_for_a_seed_and_records_its_provenance(collected, tiny_ckpt, tmp_path):
    again = tmp_path / "again"
    train([str(collected)], "tiny", str(again), progress=False)
    assert (again / "model.safetensors").read_bytes() == (tiny_ckpt / "model.safetensors").read_bytes()
    cfg = json.loads((tiny_ckpt / "config.json").read_text())
    prov = cfg["provenance"]
    assert cfg["observation_version"] == OBSERVATION_VERSION and cfg["format_version"] == ckpt.FORMAT_VERSION
    assert prov["heldout_routes"] and set(prov["heldout_routes"]) <= {"train_Accident_0", "train_ParkingExit_1"}
    assert len(prov["data_sha256"]) == 64 and prov["seed"] == 0 and prov["final_losses"]["loss"] > 0
    assert (tiny_ckpt / "loss_curve.png").stat().st_size > 1000 and (tiny_ckpt / "training.rrd").is_file()
    other = tmp_path / "seed1"
    train([str(collected)], "tiny", str(other), progress=False, seed=1)
    assert (other / "model.safetensors").read_bytes() != (tiny_ckpt / "model.safetensors").read_bytes()


def test_grpo_keeps_the_step_with_the_best_closed_loop_driving_score_on_held_out_routes(collected, tiny_ckpt, tmp_path):
    """select: closed-loop drives each evaluated step on the --init checkpoint's held-out training
    routes and keeps the step with the best DS (ties to the reward); each run stays in --out."""
    from caad_sim.train.grpo import RLConfig, train_rl

    cfg = RLConfig(steps=1, eval_every=1, rows_per_step=2, group_size=4, eval_rows=8, lr=0.05, select="closed-loop",
                   threads=1)
    res = train_rl([str(collected)], str(tiny_ckpt), str(tmp_path / "rl"), cfg, progress=False)
    held = json.loads((tiny_ckpt / "config.json").read_text())["provenance"]["heldout_routes"]
    evals = res["evals"]
    assert [e["step"] for e in evals] == [0, 1]
    for e in evals:  # the DS recorded is the run's, and the run drove exactly the held-out routes
        run = tmp_path / "rl" / "selection" / f"step_{e['step']}" / "heldout"
        names = [r["route_id"] for r in json.loads((run / "checkpoint.json").read_text())["_checkpoint"]["records"]]
        assert sorted(names) == sorted(f"RouteScenario_{h}_rep0" for h in held)
        assert e["heldout_ds"] == pytest.approx(json.loads((run / "summary.json").read_text())["driving_score"], abs=1e-4)
    best = max(evals, key=lambda e: (e["heldout_ds"], e["reward"]))
    assert res["provenance"]["step_selected"] == best["step"]
    # the weights written are the very candidate that drove the kept step's run, and not the other's
    kept = load_file(str(tmp_path / "rl" / "model.safetensors"))
    for e in evals:
        cand = load_file(str(tmp_path / "rl" / "selection" / f"step_{e['step']}" / "model.safetensors"))
        same = all(torch.equal(kept[k], cand[k]) for k in kept)
        assert same == (e["step"] == best["step"]), e["step"]
    bare = ckpt.save(tmp_path / "bare", ckpt.load(str(tiny_ckpt))[0], {})  # no held-out list to keep
    with pytest.raises(SpecError, match="select"):  # and none drawn: nothing to drive
        train_rl([str(collected)], str(bare), str(tmp_path / "rl2"), cfg.model_copy(update={"heldout_fraction": 0.0}),
                 progress=False)


def test_a_grpo_budget_in_epochs_runs_the_steps_that_draw_that_many_training_rows(collected, tiny_ckpt, tmp_path):
    from caad_sim.train.grpo import RLConfig, train_rl

    cfg = RLConfig(epochs=0.04, rows_per_step=2, group_size=4, eval_rows=8, eval_every=1000, threads=1)
    prov = train_rl([str(collected)], str(tiny_ckpt), str(tmp_path / "rl"), cfg, progress=False)["provenance"]
    assert prov["steps_run"] == math.ceil(0.04 * prov["samples"] / 2) > 1
    assert prov["epochs_run"] == pytest.approx(0.04, abs=2 / prov["samples"])


def test_collect_refuses_evaluation_routes(tmp_path):
    with pytest.raises(SpecError, match="training route set"):
        collect(load_route_set("mini54"), str(tmp_path / "d"), CollectSettings(), progress=False)


def test_collect_resume_redoes_only_the_routes_the_manifest_lacks_and_the_same_bytes(collected, tmp_path):
    out = tmp_path / "d"
    shutil.copytree(collected, out)
    manifest = json.loads((out / "manifest.json").read_text())
    kept = manifest["routes"].pop("train_Accident_0")
    (out / "manifest.json").write_text(json.dumps(manifest))
    (out / kept["file"]).unlink()
    untouched = (out / "train_ParkingExit_1.parquet").stat().st_mtime_ns
    rs = load_route_set("train")
    few = dataclasses.replace(rs, routes=tuple(r for r in rs.routes if r.id in ("train_Accident_0", "train_ParkingExit_1")))
    with pytest.raises(SpecError, match="--resume"):
        collect(few, str(out), CollectSettings(), progress=False)
    with pytest.raises(SpecError, match="same settings"):
        collect(few, str(out), CollectSettings(stride=3), progress=False, resume=True)
    got = collect(few, str(out), CollectSettings(), progress=False, resume=True)
    assert got["routes"]["train_Accident_0"]["sha256"] == kept["sha256"]
    assert got["wall_s"] > manifest["wall_s"] > 0  # the first run's time and the resumed one's
    assert (out / "train_ParkingExit_1.parquet").stat().st_mtime_ns == untouched


def test_labels_are_the_experts_plan_and_agree_with_where_the_ego_went(collected):
    cols, _, _ = load_dataset([collected])
    clean = (~cols["perturbed"]) & cols["ego_future_mask"][:, 0] & (cols["ego_status"][:, 0] > 2.0)
    gap = np.linalg.norm(cols["gt_temporal"][clean, 0] - cols["ego_future"][clean, 0], axis=-1)
    assert clean.sum() > 20 and np.median(gap) < 0.3  # the plan's 0.5 s point is where the ego was 0.5 s later
    seen = cols["agent_future_mask"].any(-1) & cols["agents_mask"][:, :, -1]
    assert seen.sum() > 0 and not (cols["agent_future_mask"].any(-1) & ~cols["agents_mask"][:, :, -1]).any()


# ------------------------------------------------------------------ checkpoints

def _observations(collected, n=5):
    cols, _, _ = load_dataset([collected])
    fields = [f.name for f in dataclasses.fields(Observation) if f.name != "version"]
    scalar = {"command": int, "traffic_light": int, "stop_kind": int, "stop_distance": float}
    return [Observation(OBSERVATION_VERSION, **{f: scalar[f](cols[f][i]) if f in scalar else cols[f][i] for f in fields})
            for i in range(0, len(cols["step"]), max(1, len(cols["step"]) // n))][:n]


def test_a_saved_and_reloaded_checkpoint_gives_the_same_plans_bit_for_bit(collected, tiny_ckpt, tmp_path):
    caad._LOADED.clear()
    a = CaADPolicy(str(tiny_ckpt))
    ckpt.save(tmp_path / "copy", a.model, json.loads((tiny_ckpt / "config.json").read_text())["provenance"])
    caad._LOADED.clear()  # b reads the copy from disk (the process cache would hand it a's model)
    b = CaADPolicy(str(tmp_path / "copy"))
    assert b.model is not a.model
    for obs in _observations(collected):
        pa, pb = a.act(obs), b.act(obs)
        assert np.array_equal(pa.temporal, pb.temporal) and np.array_equal(pa.spatial, pb.spatial)
        assert np.array_equal(pa.modes, pb.modes)
        assert pa.temporal.shape == (6, 2) and pa.modes.shape[1:] == (8, 2)
        # the traced plan, on the occupied slots, is the eager network's own on every slot
        eager = a.raw_outputs(obs)
        chosen = chosen_plan(eager, a.config.model)  # the marginal head, re-scored against the forecasts
        assert pa.selected_mode == int(chosen["mode"][0])
        assert np.allclose(pa.temporal, chosen["temporal"][0, :6].numpy(), atol=1e-5)


def test_a_process_reuses_a_loaded_checkpoint_only_while_its_content_is_the_same(collected, tiny_ckpt, tmp_path):
    folder = tmp_path / "ck"
    shutil.copytree(tiny_ckpt, folder)
    obs = _observations(collected)[0]
    first = CaADPolicy(str(folder))
    before = first.act(obs)
    assert CaADPolicy(str(folder)).model is first.model  # the next route's policy: loaded and traced once
    state = _in_memory(folder / "model.safetensors")
    state = {k: v * 0.5 if v.is_floating_point() else v for k, v in state.items()}
    save_file(state, str(folder / "model.safetensors"))  # retrained into the same folder
    again = CaADPolicy(str(folder))
    assert again.model is not first.model
    assert not np.array_equal(again.act(obs).temporal, before.temporal)


def _exported(tiny_ckpt, folder):
    shutil.copytree(tiny_ckpt, folder)
    assert main(["export", str(folder)]) == 0
    caad._LOADED.clear()
    return folder


def test_an_exported_plan_runs_in_onnx_runtime_and_plans_as_the_trace_does(collected, tiny_ckpt, tmp_path):
    caad._LOADED.clear()
    traced = CaADPolicy(str(tiny_ckpt))
    folder = _exported(tiny_ckpt, tmp_path / "exported")
    exported = CaADPolicy(str(folder))
    assert (traced._loaded.runtime, exported._loaded.runtime) == ("torchscript", "onnxruntime")
    slots = set()
    for obs in _observations(collected, 40):
        pa, pb = traced.act(obs), exported.act(obs)
        slots.add(int(obs.agents_mask[:, -1].sum()))
        assert pa.selected_mode == pb.selected_mode
        for f in ("temporal", "spatial", "modes", "mode_scores", "agent_futures"):
            assert np.allclose(getattr(pa, f), getattr(pb, f), atol=1e-4), f
        assert np.array_equal(pa.agent_ids, pb.agent_ids)
    assert len(slots) > 1  # the graph's agent slots are dynamic: several counts were planned
    again = tmp_path / "again"  # the same weights export to the same bytes, from the command a user types
    shutil.copytree(tiny_ckpt, again)
    cli = Path(sys.executable).with_name("caad-sim")
    p = subprocess.run([str(cli), "export", str(again)], capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    # it says where the export went, and not torch.onnx's or onnxscript's log of their internals
    assert "plan.onnx" in p.stderr and "torchvision" not in p.stderr and "constant folding" not in p.stderr, p.stderr
    data = (again / "plan.onnx").read_bytes()
    assert data == (folder / "plan.onnx").read_bytes()  # whoever calls the export
    assert b'File "' not in data and str(Path.cwd()).encode() not in data  # no stack traces, no paths


def test_a_plan_onnx_from_other_weights_is_passed_over_for_the_trace_with_a_warning(collected, tiny_ckpt, tmp_path, capsys):
    folder = _exported(tiny_ckpt, tmp_path / "ck")  # `caad-sim export`: its log lines go to stderr
    state = _in_memory(folder / "model.safetensors")
    save_file({k: v * 0.5 if v.is_floating_point() else v for k, v in state.items()}, str(folder / "model.safetensors"))
    capsys.readouterr()
    policy = CaADPolicy(str(folder))
    assert policy._loaded.runtime == "torchscript"
    err = capsys.readouterr().err
    assert str(folder / "plan.onnx") in err and "another config or weights" in err and "TorchScript" in err
    obs = _observations(collected)[0]
    eager = chosen_plan(policy.raw_outputs(obs), policy.config.model)  # the new weights' plan, not the export's
    assert np.allclose(policy.act(obs).temporal, eager["temporal"][0, :6].numpy(), atol=1e-5)


def test_without_onnxruntime_an_export_is_passed_over_for_the_trace(collected, tiny_ckpt, tmp_path, monkeypatch, capsys):
    folder = _exported(tiny_ckpt, tmp_path / "ck")
    monkeypatch.setitem(sys.modules, "onnxruntime", None)  # as installed with pip --no-deps: the import fails
    capsys.readouterr()
    policy = CaADPolicy(str(folder))
    assert policy._loaded.runtime == "torchscript" and "onnxruntime is not installed" in capsys.readouterr().err
    assert policy.act(_observations(collected)[0]).temporal.shape == (6, 2)


def _external_data_graph() -> bytes:
    """A valid ONNX graph whose one weight lies in a file beside it."""
    import onnx
    from onnx import TensorProto, helper, numpy_helper

    w = numpy_helper.from_array(np.zeros(4, np.float32), "w")
    w.data_location = TensorProto.EXTERNAL
    w.ClearField("raw_data")
    for k, v in (("location", "w.bin"), ("offset", "0"), ("length", "16")):
        w.external_data.add(key=k, value=v)
    g = helper.make_graph([helper.make_node("Add", ["x", "w"], ["y"])], "g",
                          [helper.make_tensor_value_info("x", TensorProto.FLOAT, [4])],
                          [helper.make_tensor_value_info("y", TensorProto.FLOAT, [4])], [w])
    return helper.make_model(g, opset_imports=[onnx.helper.make_opsetid("", 18)], ir_version=9).SerializeToString()


@pytest.mark.parametrize("content", ["garbage", "external_data"])
def test_a_plan_onnx_that_is_not_an_export_is_one_line_and_exit_2_before_any_route(content, tiny_ckpt, tmp_path, capsys):
    bad = tmp_path / "bad"
    shutil.copytree(tiny_ckpt, bad)
    (bad / "w.bin").write_bytes(np.arange(4, dtype=np.float32).tobytes())
    (bad / "plan.onnx").write_bytes(b"not a graph" * 10 if content == "garbage" else _external_data_graph())
    caad._LOADED.clear()
    out = tmp_path / "res"
    code = main(["run", "--routes", "smoke", "--route-ids", "2084", "--policy", "caad", "--checkpoint", str(bad),
                 "--out", str(out), "--quiet", "--jobs", "1"])
    err = capsys.readouterr().err.strip()
    assert code == 2 and len(err.splitlines()) == 1, err
    assert str(bad / "plan.onnx") in err and "weights inline" in err
    assert not (out / "checkpoint.json").exists()


def test_the_shipped_checkpoint_runs_its_own_current_export():
    caad._LOADED.clear()
    policy = CaADPolicy()
    assert policy._loaded.runtime == "onnxruntime"  # plan.onnx was exported from these very weights


def _in_memory(path):
    return {k: v.clone() for k, v in load_file(str(path)).items()}


def _mutations():
    def cfg_edit(**kw):
        def f(d):
            c = json.loads((d / "config.json").read_text())
            c.update(kw)
            (d / "config.json").write_text(json.dumps(c))
        return f

    def tensors(edit):
        def f(d):
            state = _in_memory(d / "model.safetensors")  # load_file maps the file we are about to rewrite
            edit(state)
            save_file(state, str(d / "model.safetensors"))
        return f

    def raw(edit):
        def f(d):
            p = d / "model.safetensors"
            p.write_bytes(edit(p.read_bytes()))
        return f

    def pickled(d):
        torch.save(_in_memory(d / "model.safetensors"), d / "model.safetensors")

    first = lambda s: sorted(s)[0]  # noqa: E731
    return {
        "format_version": (cfg_edit(format_version=99), "config.json", "format_version"),
        "observation_version": (cfg_edit(observation_version="caad-obs-0"), "config.json", "observation_version"),
        # a layout-2 model that says it was trained on layout-1 Observations
        "observation_layout": (cfg_edit(observation_version="caad-obs-2"), "config.json", "model.observation 2"),
        "normalisation": (cfg_edit(normalisation={"position_m": 1.0}), "config.json", "normalisation"),
        "unknown_key": (cfg_edit(extra_field=1), "config.json", "extra_field"),
        "missing_tensor": (tensors(lambda s: s.pop(first(s))), "model.safetensors", "missing"),
        "misshaped_tensor": (tensors(lambda s: s.__setitem__(first(s), torch.zeros(3, 3))), "model.safetensors", "shape"),
        "corrupt_header": (raw(lambda b: b[:8] + b"\xff" * 16 + b[24:]), "model.safetensors", "header"),
        "truncated": (raw(lambda b: b[: len(b) // 2]), "model.safetensors", "truncated"),
        "pickle_renamed": (pickled, "model.safetensors", "never unpickles"),
        "no_config": (lambda d: (d / "config.json").unlink(), "config.json", "missing"),
    }


@pytest.mark.parametrize("name", sorted(_mutations()))
def test_a_bad_checkpoint_is_one_line_and_exit_2_before_any_route(name, tiny_ckpt, tmp_path, capsys):
    mutate, file, words = _mutations()[name]
    bad = tmp_path / "bad"
    shutil.copytree(tiny_ckpt, bad)
    mutate(bad)
    out = tmp_path / "res"
    code = main(["run", "--routes", "smoke", "--route-ids", "2084", "--policy", "caad", "--checkpoint", str(bad),
                 "--out", str(out), "--quiet", "--jobs", "1"])
    err = capsys.readouterr().err.strip()
    assert code == 2 and len(err.splitlines()) == 1, err
    assert str(bad / file) in err and words in err
    assert not (out / "checkpoint.json").exists()


def test_a_checkpoint_for_a_policy_that_takes_none_is_refused(tiny_ckpt, tmp_path, capsys):
    code = main(["run", "--routes", "smoke", "--route-ids", "2084", "--policy", "idm", "--checkpoint", str(tiny_ckpt),
                 "--out", str(tmp_path / "r"), "--quiet"])
    assert code == 2 and "takes none" in capsys.readouterr().err


def test_a_format_2_checkpoint_reads_layout_1_and_asks_for_it(tiny_ckpt, tmp_path):
    """A checkpoint from before Observation v2 (format 2, no `model.observation`) is read as a
    layout-1 model and its policy asks the harness for layout-1 Observations; a layout-2 model
    asks for layout 2; a format-2 config that names a layout-2 Observation is refused."""
    from caad_sim.model.network import CaADPlanner

    torch.manual_seed(0)
    old = tmp_path / "old"
    ckpt.save(old, CaADPlanner(TINY.model_copy(update={"observation": 1})), {"route_set": "train"})
    c = json.loads((old / "config.json").read_text())
    assert c["observation_version"] == "caad-obs-2"
    c["format_version"] = 2
    c["model"].pop("observation")
    (old / "config.json").write_text(json.dumps(c))
    caad._LOADED.clear()
    policy = CaADPolicy(str(old))
    assert policy.config.model.observation == 1 and policy.observation_version == "caad-obs-2"
    fresh = CaADPolicy(str(tiny_ckpt))
    assert fresh.config.model.observation == 2 and fresh.observation_version == OBSERVATION_VERSION
    c["observation_version"] = OBSERVATION_VERSION
    (old / "config.json").write_text(json.dumps(c))
    with pytest.raises(SpecError, match="model.observation 1"):  # read as layout 1, it cannot say caad-obs-3
        ckpt.read_config(old)


def test_a_layout_2_model_reads_the_agents_attributes_and_the_junctions(collected, tiny_ckpt):
    from caad_sim.model.features import model_inputs, observation_columns

    caad._LOADED.clear()
    policy = CaADPolicy(str(tiny_ckpt))
    obs = next(o for o in _observations(collected, 40) if o.agents_mask[:4, -1].any())
    x = model_inputs(observation_columns(obs), policy.config.model)
    assert x["agent_attr"].shape[-1] == 6 and x["junctions"].shape[1:] == (4, 16, 3)
    x["junctions"][0, 0] = np.concatenate([np.random.default_rng(0).normal(size=(16, 2)), np.ones((16, 1))], -1)
    x["junction_valid"][0, 0] = True  # these training roads have no junction: one is drawn in
    net = policy.model
    base = net({k: torch.from_numpy(v) for k, v in x.items()})["plan_temporal"]
    for key in ("agent_attr", "junctions", "map_attr"):
        y = dict(x)
        y[key] = (x[key] + 0.5 * (x[key] != 0)).astype(np.float32)
        moved = net({k: torch.from_numpy(v) for k, v in y.items()})["plan_temporal"]
        assert not torch.allclose(base, moved), key


def test_the_shipped_checkpoint_loads_and_was_trained_on_train_routes():
    policy = CaADPolicy()
    assert policy.checkpoint == shipped_checkpoint()
    prov = policy.config.provenance
    assert prov["route_set"] == "train" and all(r.startswith("train_") for r in prov["heldout_routes"])


# ------------------------------------------------------------------ the adapter in closed loop

def test_the_example_torch_planner_runs_in_two_worker_processes_with_its_checkpoint(tmp_path):
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(REPO / "examples"), os.environ.get("PYTHONPATH", "")])}
    stopped = tmp_path / "stopped"
    stopped.mkdir()
    save_file({"cruise": torch.tensor(0.0)}, str(stopped / "model.safetensors"))
    scores = {}
    for name, extra in (("default", []), ("stopped", ["--checkpoint", str(stopped)])):
        out = tmp_path / name
        proc = subprocess.run([sys.executable, "-m", "caad_sim", "run", "--routes", "smoke", "--route-ids", "2084", "2373",
                               "--policy", "torch_planner:make_policy", "--jobs", "2", "--out", str(out), "--quiet", *extra],
                              env=env, capture_output=True, text=True, timeout=600)
        assert proc.returncode == 0, proc.stderr
        recs = json.loads((out / "checkpoint.json").read_text())["_checkpoint"]["records"]
        assert len(recs) == 2 and all(r["status"] != "Failed - Agent couldn't be set up" for r in recs)
        scores[name] = [r["scores"]["score_route"] for r in recs]
    # the checkpoint reached the factory in every worker: a planner whose cruise speed is 0 goes nowhere
    assert max(scores["stopped"]) < 5.0 < min(scores["default"])


def test_a_caad_run_records_its_modes_and_the_joint_modes_agent_futures(tiny_ckpt, tmp_path):
    out = tmp_path / "res"
    run_routes(SMOKE, "caad", str(out), jobs=1, progress=False, rerun=RERUN, route_ids=["2084"], checkpoint=str(tiny_ckpt))
    path = out / rrd_name("2084")
    assert rows(path, "/world/plan/modes") and rows(path, "/world/forecasts")
    run = json.loads((out / "run.json").read_text())
    assert len(run["checkpoint"]["sha256"]) == 64


def test_train_never_overwrites_a_checkpoint_and_names_a_missing_data_folder(tiny_ckpt, tmp_path, capsys):
    before = (tiny_ckpt / "model.safetensors").read_bytes()
    assert main(["train", "--data", str(tmp_path), "--config", "tiny", "--out", str(tiny_ckpt), "--quiet"]) == 2
    assert "holds one" in capsys.readouterr().err and (tiny_ckpt / "model.safetensors").read_bytes() == before
    assert main(["train", "--data", str(tmp_path / "none"), "--config", "tiny", "--out", str(tmp_path / "c"), "--quiet"]) == 2
    assert "manifest.json" in capsys.readouterr().err
