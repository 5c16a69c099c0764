"""Policies by reference: a built-in name, a config shipped in policies/*.yaml, `module:factory`
(any importable callable that returns a Policy), or a name an installed package registers in the
entry-point group `caad_sim.policies`. References travel to the worker processes; each builds its
own policy from the reference."""

from __future__ import annotations

import contextlib
import importlib
import inspect
import re
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Literal

from pydantic import BaseModel, Field

from caad_sim.core.errors import SpecError
from caad_sim.paths import data_dir
from caad_sim.policies.expert.config import ExpertParams
from caad_sim.scenario.models import Strict
from caad_sim.scenario.spec import load_yaml
from caad_sim.scenario.validation import validated

# The built-ins, named as a user's module:factory is: the registry sits below the model (layers:
# docs/architecture.md), so the CaAD policy, which lives with its model, is found by reference.
BUILTIN_REFS = {"expert": "caad_sim.policies.expert:ExpertPolicy", "expert-plan": "caad_sim.policies.expert:ExpertPlanPolicy",
                "cruise": "caad_sim.policies.baselines:CruisePolicy", "idm": "caad_sim.policies.baselines:IDMPolicy",
                "caad": "caad_sim.model.policy:CaADPolicy"}
BUILTIN = tuple(BUILTIN_REFS)


def builtin(name: str):
    return _factory(BUILTIN_REFS[name])


class _CruiseParams(Strict):
    speed: Annotated[float, Field(gt=0.0, le=40.0, allow_inf_nan=False, strict=True)] = 8.0


class _NoParams(Strict):
    pass


# what each kind's constructor takes
PARAMS: dict[str, type[BaseModel]] = {"cruise": _CruiseParams, "idm": _NoParams, "expert": ExpertParams, "expert-plan": ExpertParams, "caad": _NoParams}


if TYPE_CHECKING:
    PolicyKind = str
else:
    PolicyKind = Literal[BUILTIN]


class PolicyConfig(Strict):
    kind: PolicyKind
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
    out = {}
    for name in BUILTIN:
        doc = builtin(name).__doc__
        out[name] = doc.strip().splitlines()[0] if doc else ""
    for name, path in _config_paths().items():
        try:
            cfg, params = _config(path)
            out[name] = cfg.description or f"{cfg.kind} with {params}"
        except SpecError as e:
            out[name] = f"(unusable: {e})"
    for name, ep in sorted(_entry_points().items()):  # installed packages' policies, without importing them
        out.setdefault(name, f"entry point {ep.value}")
    return out


ENTRY_POINT_GROUP = "caad_sim.policies"
FACTORY_REF = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z_][A-Za-z0-9_]*)*:[A-Za-z_][A-Za-z0-9_]*$")


def _entry_points() -> dict:
    from importlib.metadata import entry_points

    return {ep.name: ep for ep in entry_points(group=ENTRY_POINT_GROUP)}


def _factory(ref: str):
    """The callable a reference names: `module:factory`, or an entry point's target."""
    if FACTORY_REF.match(ref):
        module_name, attr = ref.split(":")
        try:
            module = importlib.import_module(module_name)
        except ImportError as e:
            hint = ""
            if isinstance(e, ModuleNotFoundError) and e.name == module_name.split(".")[0]:
                hint = ("; the caad-sim command does not look in the current folder: run it with PYTHONPATH=. "
                        "(or the module's folder), or install the module")
            raise SpecError("--policy", "policy", f"an importable module:factory ({e}{hint})", ref) from None
        factory = getattr(module, attr, None)
        if not callable(factory):
            raise SpecError("--policy", "policy", f"a callable '{attr}' in module {module_name}", ref)
        return factory
    ep = _entry_points().get(ref)
    if ep is not None:
        try:
            return ep.load()
        except Exception as e:
            raise SpecError("--policy", "policy", f"an entry point of {ENTRY_POINT_GROUP} that loads "
                            f"({type(e).__name__}: {e})", ref) from None
    return None


def _check_policy(policy, ref: str):
    missing = [m for m in ("reset", "act") if not callable(getattr(policy, m, None))]
    if missing:
        raise SpecError("--policy", "policy", f"a factory that returns a Policy (no {', '.join(missing)}())", ref)
    return policy


def _takes_checkpoint(factory) -> bool:
    try:
        params = inspect.signature(factory).parameters
    except (TypeError, ValueError):
        return True  # a builtin or extension callable: let the call itself say
    return "checkpoint" in params or any(p.kind is p.VAR_KEYWORD for p in params.values())


def check_reference(name: str) -> None:
    """What can be checked of a policy reference without running any of its code: a config file in
    policies/ validates, a built-in exists, anything else looks like module:factory or an entry
    point's name. Building it (policy code) happens in a worker."""
    path = _config_paths().get(name)
    if path is not None:
        _config(path)
    elif name not in BUILTIN and not FACTORY_REF.match(name) and name not in _entry_points():
        known = sorted(set(BUILTIN) | set(_config_paths()) | set(_entry_points()))
        raise SpecError("--policy", "policy", f"one of {', '.join(known)}, or module:factory", name)


def is_shipped(name: str) -> bool:
    """A policy caad-sim ships (a built-in, or a config in policies/ of a built-in kind): trusted to
    run beside the engine. Any other runs in a process of its own (runner/policy_process.py)."""
    return name in BUILTIN or name in _config_paths()


def make_policy(name: str, checked: bool = False, checkpoint: str | None = None):
    """The policy `name`: a config in policies/ (only that file is read), a built-in class, a
    `module:factory` or an entry point; `checkpoint` (--checkpoint) is handed to it as the
    keyword argument `checkpoint`.
    `checked=True` (the main process, before any route) turns a constructor that raises into bad
    input; in a worker its exception is that route's "Agent couldn't be set up". A SpecError (a
    checkpoint that does not load, say) is bad input in both."""
    path = _config_paths().get(name)
    if path is not None:
        cfg, params = _config(path)
        cls, where = builtin(cfg.kind), str(path)
    elif name in BUILTIN:
        cls, params, where = builtin(name), {}, "--policy"
    elif (factory := _factory(name)) is not None:
        cls, params, where = factory, {}, "--policy"
    else:
        known = sorted(set(BUILTIN) | set(_config_paths()) | set(_entry_points()))
        raise SpecError("--policy", "policy", f"one of {', '.join(known)}, or module:factory", name)
    if checkpoint is not None:
        if not _takes_checkpoint(cls):
            raise SpecError("--checkpoint", "checkpoint", f"a policy that takes a checkpoint ({name} takes none)",
                            checkpoint)
        params = {**params, "checkpoint": str(checkpoint)}
    try:
        policy = cls(**params)
    except SpecError:
        raise
    except Exception as e:
        if not checked:
            raise
        raise SpecError(where, "policy", f"a policy whose constructor succeeds ({type(e).__name__}: {e})", name) from None
    _check_policy(policy, name)
    if not getattr(policy, "name", None):
        with contextlib.suppress(AttributeError):
            policy.name = name
    if not hasattr(policy, "privileged"):  # a plain factory's policy reads the Observation only
        policy.privileged = False
    return policy
