"""Reading a results folder back (`--resume`, `compare`, the gate), trusting nothing in it: every
number finite and in its range, every field of the type `caad-sim run` writes, and each record's
scores re-derived from its route completion and infractions. A folder that fails any check is bad
input (one line, exit 2), never a traceback and never a verdict: the gate must not pass NaN."""

from __future__ import annotations

import json
import math
from pathlib import Path

from caad_sim.core.errors import SpecError
from caad_sim.metrics import events as ev
from caad_sim.metrics.record import RouteRecord, ScoreKey, route_id_of

CHECKPOINT = "checkpoint.json"
RUN = "run.json"
SCORE_TOLERANCE = 1e-4  # the scores are rounded to 6 decimals when written
MAX_JSON_BYTES = 256 * 1024 * 1024


def _no_constant(name: str):
    raise ValueError(f"{name} is not a number JSON allows")


def read_json(path: Path, what: str):
    """A JSON file as caad-sim writes it: UTF-8, no NaN or Infinity, nested within reason."""
    path = Path(path)
    try:
        if path.stat().st_size > MAX_JSON_BYTES:
            raise SpecError(path, "<file>", f"a {what} JSON file under {MAX_JSON_BYTES >> 20} MiB")
        return json.loads(path.read_bytes().decode("utf-8"), parse_constant=_no_constant)
    except json.JSONDecodeError as e:
        raise SpecError(path, "<file>", f"a valid {what} JSON file (line {e.lineno}: {e.msg})") from None
    except UnicodeDecodeError:
        raise SpecError(path, "<file>", f"a UTF-8 {what} JSON file") from None
    except RecursionError:
        raise SpecError(path, "<file>", f"a {what} JSON file nested as caad-sim writes it (far too deep)") from None
    except ValueError as e:  # NaN / Infinity
        raise SpecError(path, "<file>", f"a {what} JSON file of finite numbers ({e})") from None
    except OSError as e:
        raise SpecError(path, "<file>", f"a readable {what} JSON file ({e.strerror})") from None


def number(value, path, field: str, lo: float | None = None, hi: float | None = None) -> float:
    """`value` as a finite number within [lo, hi], or bad input naming the field."""
    ok = isinstance(value, int | float) and not isinstance(value, bool) and math.isfinite(value)
    if not ok or (lo is not None and value < lo) or (hi is not None and value > hi):
        span = "" if lo is None else f" in [{lo:g}, {hi:g}]" if hi is not None else f" >= {lo:g}"
        raise SpecError(path, field, f"a finite number{span}", value)
    return float(value)


def _check_record(r, path, i: int) -> None:
    where = f"_checkpoint.records[{i}]"
    for key, kind in (("route_id", str), ("index", int), ("save_name", str), ("status", str), ("scores", dict),
                      ("scenario_name", str), ("infractions", dict), ("meta", dict)):
        if not isinstance(r, dict) or not isinstance(r.get(key), kind) or isinstance(r.get(key), bool):
            raise SpecError(path, f"{where}.{key}", f"a {kind.__name__} as `caad-sim run` writes it",
                            r.get(key) if isinstance(r, dict) else r)
    if not r["route_id"].startswith("RouteScenario_") or Path(r["save_name"]).name != r["save_name"] \
            or r["save_name"] in ("", ".", ".."):
        raise SpecError(path, where, "a RouteScenario_<id>_rep<k> record with a plain save_name", r["route_id"])
    if r["status"] not in ("Perfect", "Completed", "Failed") and not r["status"].startswith("Failed - "):
        raise SpecError(path, f"{where}.status", "Perfect, Completed or Failed[ - reason]", r["status"])
    s = r["scores"]
    number(s.get("score_route"), path, f"{where}.scores.score_route", 0.0, 100.0)
    number(s.get("score_penalty"), path, f"{where}.scores.score_penalty", 0.0, 1.0)
    number(s.get("score_composed"), path, f"{where}.scores.score_composed", 0.0, 100.0)
    for key in ev.INFRACTION_KEYS:
        v = r["infractions"].get(key)
        if not isinstance(v, list) or not all(isinstance(m, str) for m in v):
            raise SpecError(path, f"{where}.infractions.{key}", "a list of infraction messages", v)
    for key in ("route_length", "duration_game", "duration_system"):
        number(r["meta"].get(key), path, f"{where}.meta.{key}", 0.0)


def checkpoint_records(doc, path: Path) -> list[RouteRecord]:
    """The records of a checkpoint.json, each checked for every field a reader relies on."""
    records = doc.get("_checkpoint", {}).get("records") if isinstance(doc, dict) else None
    if not isinstance(doc, dict) or not isinstance(doc.get("_checkpoint"), dict) or not isinstance(records, list):
        raise SpecError(path, "_checkpoint.records", "the leaderboard's checkpoint layout written by `caad-sim run`")
    for i, r in enumerate(records):
        _check_record(r, path, i)
    names = [r["route_id"] for r in records]
    if len(set(names)) != len(names):
        raise SpecError(path, "_checkpoint.records", "one record per route run", sorted(n for n in names
                        if names.count(n) > 1)[0])
    return records


def progress(doc, path: Path, records: list[RouteRecord]) -> tuple[int, int]:
    """(done, total) of a checkpoint.json, consistent with its records."""
    p = doc["_checkpoint"].get("progress", [len(records), len(records)])
    if not (isinstance(p, list) and len(p) == 2 and all(isinstance(v, int) and not isinstance(v, bool) for v in p)
            and p[0] == len(records) and 0 <= p[0] <= p[1]):
        raise SpecError(path, "_checkpoint.progress", f"[routes done, routes total] with {len(records)} done", p)
    return p[0], p[1]


def checked_route_info(info, path: Path, record: RouteRecord) -> dict:
    """A record's route_info.json: an object naming the record's route, whose events are objects
    with a key and, where given, finite numbers."""
    if not isinstance(info, dict):
        raise SpecError(path, "<root>", "the JSON object `caad-sim run` writes", type(info).__name__)
    for key, kind in (("route_id", str), ("scenario_type", str), ("abilities", list), ("events", list)):
        if not isinstance(info.get(key), kind):
            raise SpecError(path, key, f"a {kind.__name__} as `caad-sim run` writes it", info.get(key))
    if info["route_id"] != route_id_of(record["route_id"]):
        raise SpecError(path, "route_id", f"the route of its record ({route_id_of(record['route_id'])})",
                        info["route_id"])
    for i, e in enumerate(info.get("events", [])):
        if not isinstance(e, dict) or not isinstance(e.get("key"), str):
            raise SpecError(path, f"events[{i}]", "an event object with a key", e)
        for field in ("value", "distance", "step"):
            if e.get(field) is not None:
                number(e[field], path, f"events[{i}].{field}")
    if not isinstance(info.get("route_points"), int) or info["route_points"] < 0:
        raise SpecError(path, "route_points", "the route's number of points (a whole number)", info.get("route_points"))
    if info.get("first_junction_index") is not None and not isinstance(info["first_junction_index"], int):
        raise SpecError(path, "first_junction_index", "the index of the route's first junction point, or null",
                        info["first_junction_index"])
    abilities = info.get("abilities", [])
    if not isinstance(abilities, list) or not all(isinstance(a, str) for a in abilities):
        raise SpecError(path, "abilities", "a list of ability names", abilities)
    return info


def verify_scores(record: RouteRecord, info: dict, path: Path) -> None:
    """The record's penalty and Driving Score as its infractions and route completion give them
    (route_info.json holds the outside-lanes percentages the record keeps only as text)."""
    lanes = [float(e["value"]) for e in info.get("events", ()) if e["key"] == "outside_route_lanes"
             and e.get("value") is not None]
    if len(lanes) != len(record["infractions"]["outside_route_lanes"]) or not all(0 <= v <= 100 for v in lanes):
        raise SpecError(path, "events", f"one outside_route_lanes event (0-100 %) per infraction of "
                        f"{record['route_id']} in checkpoint.json", len(lanes))
    penalty = math.prod(ev.PENALTY_FACTOR[k] ** len(record["infractions"][k]) for k in ev.PENALTY_FACTOR)
    penalty *= math.prod(1.0 - v / 100.0 for v in lanes)
    s = record["scores"]
    composed = max(s["score_route"] * penalty, 0.0)
    checks: tuple[tuple[ScoreKey, float], ...] = (("score_penalty", penalty), ("score_composed", composed))
    for key, want in checks:
        if abs(s[key] - want) > SCORE_TOLERANCE * max(1.0, abs(want)):
            raise SpecError(path.parent.parent / CHECKPOINT, f"{record['route_id']}.scores.{key}",
                            f"{want:.6f}, as the record's route completion and infractions give it", s[key])
    if record["status"] in ("Perfect", "Completed") and s["score_route"] < 100.0:
        raise SpecError(path.parent.parent / CHECKPOINT, f"{record['route_id']}.status",
                        "a Failed status for a route not completed", record["status"])


def read_run(folder: Path) -> dict:
    folder = Path(folder)
    run = read_json(folder / RUN, "run") if (folder / RUN).exists() else {}
    if not isinstance(run, dict):
        raise SpecError(folder / RUN, "<root>", "the JSON object of run settings `caad-sim run` writes",
                        type(run).__name__)
    return run


def read_results(folder: Path, route_info) -> tuple[dict, list[RouteRecord], dict[str, dict], tuple[int, int]]:
    """(run settings, records, route_info by record name, progress) of a results folder, every
    record checked and its scores re-derived. `route_info(record)` is the path of its route_info.json."""
    folder = Path(folder)
    if not (folder / CHECKPOINT).is_file():
        raise SpecError(folder, CHECKPOINT, "a results folder written by `caad-sim run`")
    run = read_run(folder)
    doc = read_json(folder / CHECKPOINT, "checkpoint")
    records = checkpoint_records(doc, folder / CHECKPOINT)
    done = progress(doc, folder / CHECKPOINT, records)
    infos = {}
    for r in records:
        path = route_info(r)
        infos[r["route_id"]] = checked_route_info(read_json(path, "route_info"), path, r)
        verify_scores(r, infos[r["route_id"]], path)
    return run, records, infos, done
