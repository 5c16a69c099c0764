"""The model's hyper-parameters and the ablation switches of the CaAD paper's table 3, as one
strict pydantic model that a checkpoint's config.json carries."""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import Field, model_validator

from caad_sim.scenario.models import Strict

PLAN_STEPS = 8  # temporal waypoints every 0.5 s for 4 s (NAVSIM-style scoring needs 4 s)
PATH_POINTS = 10  # spatial path points every 2 m
FUTURE_STEPS = 8  # agent futures every 0.5 s for 4 s
HISTORY_STRIDE = 5  # the Observation's 2 s history at 10 Hz, read every 0.5 s: 5 frames


def _int(lo: int, hi: int) -> Any:
    """The constraint of a strict int in [lo, hi], as `Annotated[int, _int(lo, hi)]`."""
    return Field(ge=lo, le=hi, strict=True)


class ModelConfig(Strict):
    d_model: Annotated[int, _int(16, 512)] = 64
    heads: Annotated[int, _int(1, 16)] = 4
    encoder_layers: Annotated[int, _int(1, 8)] = 2
    ego_modes: Annotated[int, _int(1, 64)] = 6  # planning modes of the marginal ego head
    agent_modes: Annotated[int, _int(1, 16)] = 3  # K marginal modes per agent
    joint_modes: Annotated[int, _int(1, 16)] = 6  # M ego-centric joint scene modes
    max_agents: Annotated[int, _int(1, 32)] = 16  # nearest agents the model reads (the Observation holds 32)
    max_polylines: Annotated[int, _int(1, 32)] = 24
    # The Observation layout it reads (core/observation.py LAYOUT): 2 adds the agents' blinkers,
    # acceleration and flags, the lanes' attributes and lights, the junction areas and the ego's
    # right of way (checkpoint format 3; a format 1 or 2 checkpoint reads layout 1)
    observation: Literal[1, 2] = 2
    # --- table 3's switches ---
    joint: bool = True  # the ego-centric joint-causal module (False: the Base model)
    selection: Literal["spatial", "temporal"] = "spatial"  # the ego cue that selects interacting agents
    ego_centric: bool = True  # m* by the ego's error alone (False: all-agent winner-takes-all)
    interaction_radius: Annotated[float, Field(gt=0.0, le=10.0)] = 2.5  # m: "collision" with the ego cue
    # --- how it drives and trains (checkpoint format 2; a format-1 checkpoint reads as LEGACY) ---
    drive: Literal["marginal", "joint"] = "marginal"  # the paper drives on the marginal head; "joint": mu of the joint head (ablation)
    anchors: Literal["speed", "progress"] = "speed"  # speed: acceleration profiles from the ego's own speed; progress: absolute (format 1)
    joint_loss: Literal["robust", "wta-nll"] = "robust"  # robust: anchor-assigned modes, L1 on mu, NLL on a detached mu, softplus sigma
    collision_rescore: bool = True  # HiP-AD: a mode that meets an agent's forecast is passed over (if another does not)
    # how "meets" is tested: "centre", centres within 2 m at one time; "box", the ego's and the agent's
    # boxes (their sizes, headings along their paths) overlap at one time
    collision_test: Literal["centre", "box"] = "centre"
    # --- loss weights (HiP-AD: classification 0.5, regression 1.0) ---
    w_cls: Annotated[float, Field(ge=0.0, le=10.0)] = 0.5
    w_reg: Annotated[float, Field(ge=0.0, le=10.0)] = 1.0
    w_agents: Annotated[float, Field(ge=0.0, le=10.0)] = 0.5
    w_joint: Annotated[float, Field(ge=0.0, le=10.0)] = 1.0
    focal_gamma: Annotated[float, Field(ge=0.0, le=5.0)] = 2.0

    @model_validator(mode="after")
    def _joint_head_exists(self):
        if self.drive == "joint" and not self.joint:
            raise ValueError("drive 'joint' needs the joint module (joint: true)")
        return self


# What a checkpoint of format 1 (before these switches) was: read with these values, it drives as it did
LEGACY = {"anchors": "progress", "joint_loss": "wta-nll", "collision_rescore": False}
LAYOUT_1 = {"observation": 1}  # what a checkpoint of format 1 or 2 (before Observation v2) reads


class TrainConfig(Strict):
    model: ModelConfig = ModelConfig()
    epochs: Annotated[int, _int(1, 1000)] = 12
    batch_size: Annotated[int, _int(1, 4096)] = 128
    # The CaAD paper trains at 2e-4; this small model on 27 k samples barely moved at 2e-4 (held-out
    # plan ADE 8.4 m after 3 epochs) and learns at 1e-3 with warm-up (docs/training.md)
    lr: Annotated[float, Field(gt=0.0, le=1.0)] = 1e-3
    weight_decay: Annotated[float, Field(ge=0.0, le=1.0)] = 0.01
    warmup_steps: Annotated[int, _int(0, 100000)] = 200
    grad_clip: Annotated[float, Field(gt=0.0, le=100.0)] = 5.0
    heldout_fraction: Annotated[float, Field(ge=0.0, lt=1.0)] = 0.1  # of train's routes, for selection
    seed: Annotated[int, _int(0, 2**31 - 1)] = 0
    # Rows where the expert pulls away from a standstill or brakes hard from speed are rare and decide
    # closed-loop success: drawn this many times as often as the others (1: uniform)
    oversample: Annotated[float, Field(ge=1.0, le=50.0)] = 4.0
    threads: Annotated[int, _int(1, 64)] = 2


# Named configurations (`caad-sim train --config NAME`): the shipped planner and table 3's variants.
PRESETS: dict[str, dict] = {
    "caad-small": {},
    "base": {"model": {"joint": False}},  # Base: no joint module
    "joint-drives": {"model": {"drive": "joint"}},  # the joint head's mu drives (not the paper's inference)
    "layout-1": {"model": LAYOUT_1},  # reads Observation v1 only: the control for v2's inputs
    "temporal-selection": {"model": {"selection": "temporal"}},  # Model B: temporal cue
    "no-ego-centric": {"model": {"ego_centric": False}},  # Model C: all-agent winner-takes-all
    "tiny": {"epochs": 1, "batch_size": 16, "warmup_steps": 0,
             "model": {"d_model": 16, "heads": 2, "encoder_layers": 1, "max_agents": 4, "max_polylines": 4}},
}
