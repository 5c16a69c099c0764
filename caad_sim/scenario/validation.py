"""Validation of the files users write, against the models of models.py: `validated` turns the
first mistake into one SpecError naming the file, the field and what was expected, and
`resolve_refs` makes a scenario spec a route's own (every '$name' the route's value, checked
against the field it fills)."""

from __future__ import annotations

import math
from typing import Any, TypeVar

from pydantic import BaseModel, ValidationError

from caad_sim.core.errors import SpecError
from caad_sim.scenario import models
from caad_sim.scenario.models import ACTOR_MODELS, BEHAVIOUR_NAMES, ID_PATTERN, PARAM_REF, ROAD_TAGS, TOWN_PATTERN

M = TypeVar("M", bound=BaseModel)


def _substitute(doc: Any, params: dict) -> Any:
    """`doc` with each '$name' replaced by params[name]; a mapping's key whose '$name' the route
    lacks is dropped, so that the field's default applies."""
    if isinstance(doc, dict):
        out = {}
        for k, v in doc.items():
            if isinstance(v, str) and v.startswith("$") and v[1:] not in params:
                continue
            out[k] = _substitute(v, params)
        return out
    if isinstance(doc, list):
        return [_substitute(v, params) for v in doc]
    if isinstance(doc, str) and doc.startswith("$"):
        return params[doc[1:]]
    return doc


def resolve_refs(spec: M, params: dict, source, where: str) -> M:
    """`spec` with every '$name' replaced by the route's parameter `name` (the field's default where
    the route has none), validated again: a route's value is held to the range of the field it
    fills, and an actor reads numbers, never '$name'. A mistake names the route file and the field
    (`where`, for example "routes[3]: actors[0]")."""
    doc = spec.model_dump(by_alias=True, exclude_unset=True)
    resolved = _substitute(doc, params)
    return spec if resolved == doc else validated(type(spec), resolved, source, where)


def param_refs(doc: Any, where: str = "") -> list[tuple[str, str]]:
    """Every ('$name' parameter, field path) a scenario mapping reads."""
    out = []
    if isinstance(doc, dict):
        for k, v in doc.items():
            out += param_refs(v, f"{where}.{k}" if where else str(k))
    elif isinstance(doc, list):
        for i, v in enumerate(doc):
            out += param_refs(v, f"{where}[{i}]")
    elif isinstance(doc, str) and doc.startswith("$"):
        out.append((doc[1:], where))
    return out


TYPE_TAGS = {"float", "int", "str", "bool", "dict", "list", "none", "constrained-str", "constrained-float",
             "constrained-int"}


def _is_tag(part) -> bool:
    """pydantic's name for a union branch or validator in an error's location, not a key."""
    text = str(part)
    names = vars(models)
    return (text in BEHAVIOUR_NAMES or text in TYPE_TAGS or "[" in text or text.startswith("function-")
            or (text[:1].isupper() and text in names and isinstance(names[text], type)))


def _field_path(loc: tuple, prefix: str = "", keep_last: bool = False) -> str:
    out = prefix
    for i, part in enumerate(loc):
        if isinstance(part, int):
            out += f"[{part}]"
        elif _is_tag(part) and not (keep_last and i == len(loc) - 1):
            continue
        else:
            out += f".{part}" if out else str(part)
    return out or "<root>"


PATTERN_WORDS = {
    ID_PATTERN: "1 to 64 letters, digits, '_', '.' or '-', starting with a letter or digit",
    TOWN_PATTERN: "1 to 32 letters, digits, '.' or '-', starting with a letter or digit",
    PARAM_REF: "'$name', a route parameter",
}


def _short(value: Any):
    """The offending value as the error line shows it: short, one line."""
    if isinstance(value, str):
        return value if len(value) <= 80 and "\n" not in value else repr(value)[:77] + "..."
    text = repr(value)
    return value if len(text) <= 80 else text[:77] + "..."


def validated(model: type[M], doc: Any, path, prefix: str = "") -> M:
    """`model` from `doc`, or the first mistake as a SpecError(path, field, expected, got)."""
    try:
        return model.model_validate(doc)
    except ValidationError as e:
        errors = e.errors(include_url=False)
        # a misspelt key explains the 'missing' one next to it: name it first
        err = next((x for x in errors if x["type"] == "extra_forbidden"), errors[0])
        got = err.get("input")
        if isinstance(got, str) and got.startswith("$"):  # number-or-'$param': the '$param' branch speaks
            err = next((x for x in errors if x["loc"][:-1] == err["loc"][:-1] and x["type"] not in
                        ("float_parsing", "int_parsing", "literal_error")), err)
        loc = _field_path(tuple(err["loc"]), prefix, keep_last=err["type"] == "extra_forbidden")
        msg = err["msg"].removeprefix("Value error, ").removeprefix("Input should be ")
        if err["type"] == "extra_forbidden":
            known = _known_fields(model, tuple(p for p in err["loc"][:-1]
                                               if not _is_tag(p) or p in BEHAVIOUR_NAMES or p in ROAD_TAGS))
            msg = f"a known key ({', '.join(known)})" if known else "no such key"
            raise SpecError(path, loc, msg) from None
        if err["type"] == "missing":
            raise SpecError(path, loc, "a value (missing)") from None
        got = err.get("input")
        if isinstance(got, float) and not math.isfinite(got):
            msg = "a finite number"
        elif err["type"] == "literal_error" and loc.rsplit(".", 1)[-1] in ("scenario_type", "type"):
            msg = "one of the 44 Bench2Drive scenario types (see `caad-sim list scenarios`)"
        elif err["type"] == "string_pattern_mismatch":
            msg = PATTERN_WORDS.get(str(err.get("ctx", {}).get("pattern")), msg)
        raise SpecError(path, loc, msg[0].lower() + msg[1:] if msg else "a valid value",
                        None if isinstance(got, (dict, list)) else _short(got)) from None


def _known_fields(model: type[BaseModel], loc: tuple) -> list[str]:
    """The keys the model accepts at `loc` (for the unknown-key message)."""
    current: type[BaseModel] | None = model
    for part in loc:
        if isinstance(part, int) or current is None:
            continue
        if part in ACTOR_MODELS or part in ROAD_TAGS:
            current = ACTOR_MODELS.get(part) or ROAD_TAGS[part]
            continue
        field = current.model_fields.get(part) if hasattr(current, "model_fields") else None
        if field is None:
            return []
        current = _model_in(field.annotation)
    if current is None or not hasattr(current, "model_fields"):
        return []
    return [f.alias or name for name, f in current.model_fields.items()]


def _model_in(annotation) -> type[BaseModel] | None:
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return annotation
    for arg in getattr(annotation, "__args__", ()) or ():
        found = _model_in(arg)
        if found is not None:
            return found
    return None
