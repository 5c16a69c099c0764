"""Policies by name: the built-in ones and the configs shipped in policies/*.yaml."""

from __future__ import annotations

import yaml

from caad_sim.paths import data_dir
from caad_sim.policies.baselines import CruisePolicy, IDMPolicy
from caad_sim.policies.expert import ExpertPolicy
from caad_sim.scenario.errors import SpecError

BUILTIN = {"expert": ExpertPolicy, "cruise": CruisePolicy, "idm": IDMPolicy}


def _configs() -> dict:
    out = {}
    for path in sorted(data_dir("policies").glob("*.yaml")):
        try:
            doc = yaml.safe_load(path.read_text()) or {}
        except yaml.YAMLError as e:
            raise SpecError(path, "<file>", f"valid YAML: {e}") from None
        if not isinstance(doc, dict) or doc.get("kind") not in BUILTIN:
            raise SpecError(path, "kind", f"one of {sorted(BUILTIN)}", doc.get("kind") if isinstance(doc, dict) else doc)
        out[path.stem] = doc
    return out


def available_policies() -> dict[str, str]:
    """name -> one-line description."""
    out = {name: (cls.__doc__ or "").strip().splitlines()[0] if cls.__doc__ else "" for name, cls in BUILTIN.items()}
    for name, doc in _configs().items():
        out[name] = str(doc.get("description", f"{doc['kind']} with {doc.get('params', {})}"))
    return out


def make_policy(name: str):
    configs = _configs()
    if name in configs:
        doc = configs[name]
        policy = BUILTIN[doc["kind"]](**(doc.get("params") or {}))
        policy.name = name
        return policy
    if name in BUILTIN:
        return BUILTIN[name]()
    raise SpecError("--policy", "policy", f"one of {', '.join(sorted(available_policies()))}", name)
