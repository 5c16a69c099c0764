"""Policies by name: the built-in ones and the configs shipped in policies/*.yaml."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Literal

from pydantic import Field

from caad_sim.paths import data_dir
from caad_sim.policies.baselines import CruisePolicy, IDMPolicy
from caad_sim.policies.expert import ExpertPolicy
from caad_sim.scenario.errors import SpecError
from caad_sim.scenario.models import Strict, validated
from caad_sim.scenario.spec import load_yaml

BUILTIN = {"expert": ExpertPolicy, "cruise": CruisePolicy, "idm": IDMPolicy}


class _CruiseParams(Strict):
    speed: Annotated[float, Field(gt=0.0, le=40.0, allow_inf_nan=False, strict=True)] = 8.0


class _NoParams(Strict):
    pass


PARAMS = {"cruise": _CruiseParams, "idm": _NoParams, "expert": _NoParams}  # what each kind's constructor takes


class PolicyConfig(Strict):
    kind: Literal[tuple(BUILTIN)]
    description: str = ""
    params: dict = {}


def _config_paths() -> dict[str, Path]:
    return {p.stem: p for p in sorted(data_dir("policies").glob("*.yaml"))}


def _config(path: Path) -> tuple[PolicyConfig, dict]:
    """A policy config file, validated: its kind and the parameters that kind's constructor takes."""
    doc = load_yaml(path)
    if not isinstance(doc, dict):
        raise SpecError(path, "<root>", "a mapping with 'kind' and optional 'params'", type(doc).__name__)
    cfg = validated(PolicyConfig, doc, path)
    params = validated(PARAMS[cfg.kind], cfg.params, path, "params").model_dump(exclude_unset=True)
    return cfg, params


def available_policies() -> dict[str, str]:
    """name -> one-line description (a config file that does not validate says so)."""
    out = {name: (cls.__doc__ or "").strip().splitlines()[0] if cls.__doc__ else "" for name, cls in BUILTIN.items()}
    for name, path in _config_paths().items():
        try:
            cfg, params = _config(path)
            out[name] = cfg.description or f"{cfg.kind} with {params}"
        except SpecError as e:
            out[name] = f"(unusable: {e})"
    return out


def make_policy(name: str, checked: bool = False):
    """The policy `name`: a config in policies/ (only that file is read) or a built-in class.
    `checked=True` (the main process, before any route) turns a constructor that raises into bad
    input; in a worker its exception is that route's "Agent couldn't be set up"."""
    path = _config_paths().get(name)
    if path is not None:
        cfg, params = _config(path)
        cls, where = BUILTIN[cfg.kind], str(path)
    elif name in BUILTIN:
        cls, params, where = BUILTIN[name], {}, "--policy"
    else:
        raise SpecError("--policy", "policy", f"one of {', '.join(sorted(set(BUILTIN) | set(_config_paths())))}", name)
    try:
        policy = cls(**params)
    except Exception as e:
        if not checked:
            raise
        raise SpecError(where, "policy", f"a policy whose constructor succeeds ({type(e).__name__}: {e})", name) from None
    policy.name = name
    return policy
