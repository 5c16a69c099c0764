"""GRPO's settings (`--stage rl`'s YAML) and the constants of the reward's map."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Literal

from pydantic import Field

from caad_sim.core.errors import SpecError
from caad_sim.core.types import AGENT_KINDS
from caad_sim.metrics.pdms import PDMParams
from caad_sim.scenario.models import Strict
from caad_sim.scenario.validation import validated

LANE_WIDTH = 3.5  # m: the Observation carries lane centrelines, not widths


ON_ROUTE_M = 1.0  # a lane whose points mostly lie this close to the route is on the route


DT = PDMParams.dt  # the PDMS grid the reward scores on


STEPS_05 = 8  # the head's 0.5 s steps


STATIC = AGENT_KINDS.index("static")


class RLConfig(Strict):
    """GRPO settings (docs/training.md gives the choices and where they come from)."""

    steps: Annotated[int, Field(ge=1, le=100000)] = 200
    # when set, the budget in epochs of the training rows instead (steps = epochs x rows / rows_per_step)
    epochs: Annotated[float | None, Field(gt=0.0, le=100.0)] = None
    rows_per_step: Annotated[int, Field(ge=1, le=512)] = 8
    # G samples per row, over its modes: 48 keeps the former budget of 8 per (row, mode) of 6 modes
    group_size: Annotated[int, Field(ge=2, le=256)] = 48
    clip_eps: Annotated[float, Field(gt=0.0, le=1.0)] = 0.2
    inner_epochs: Annotated[int, Field(ge=1, le=16)] = 2  # updates on one batch of rollouts (so the clip acts)
    sigma_floor: Annotated[float, Field(gt=0.0, le=5.0)] = 0.1  # m
    # s: the correlation length of a sample's noise over its horizon (0: every waypoint on its own)
    noise_corr_s: Annotated[float, Field(ge=0.0, le=10.0)] = 1.0
    base_sigma: Annotated[float, Field(gt=0.0, le=5.0)] = 0.5  # m: Model A's fixed sigma
    lr: Annotated[float, Field(gt=0.0, le=1.0)] = 2e-5
    # the anchor: on labels that show the expert's gap waits it lifts the held-out reward from 0.51
    # (no anchor) to 0.72; on the older labels it pulled the policy into the flows (docs/training.md)
    il_weight: Annotated[float, Field(ge=0.0, le=100.0)] = 1.0
    futures: Literal["predicted", "logged"] = "logged"
    eval_every: Annotated[int, Field(ge=1, le=100000)] = 50
    # how a step is kept: "reward", the held-out open-loop reward; "closed-loop", the Driving Score of
    # a closed-loop run on the held-out training routes at every evaluation (ties go to the reward)
    select: Literal["reward", "closed-loop"] = "reward"
    select_routes: str = "train"  # the route set that holds those routes (a name or a YAML file)
    select_jobs: Annotated[int, Field(ge=1, le=256)] = 2
    eval_rows: Annotated[int, Field(ge=1, le=100000)] = 256
    grad_clip: Annotated[float, Field(gt=0.0, le=100.0)] = 5.0
    heldout_fraction: Annotated[float, Field(ge=0.0, lt=1.0)] = 0.1
    seed: Annotated[int, Field(ge=0, le=2**31 - 1)] = 0
    threads: Annotated[int, Field(ge=1, le=64)] = 2


def load_rl_config(ref: str | None) -> RLConfig:
    if ref is None:
        return RLConfig()
    path = Path(ref)
    if path.suffix in (".yaml", ".yml") and path.is_file():
        from caad_sim.scenario.spec import load_yaml

        return validated(RLConfig, load_yaml(path) or {}, path)
    raise SpecError("--rl-config", "rl-config", "a YAML file of RLConfig fields", ref)
