"""A policy caad-sim does not ship (`module:factory`, an entry point) runs in a process of its own,
a child of the worker that runs the engine and the scorer. It cannot patch the episode loop, the
criteria or the scores, nor reach the worker's result pipe: it sees what it is sent (the
Observation, and the WorldView when it is privileged) and sends back a Plan or a Control as plain
data, which the worker checks and rebuilds. It dies with its worker (same process group, parent-
death signal), and anything it does wrong is its route's agent crash."""

from __future__ import annotations

import multiprocessing as mp
import os
import signal
import traceback
from multiprocessing.connection import wait

import numpy as np

from caad_sim.core.errors import SpecError, short
from caad_sim.core.observation import OBSERVATION_VERSION
from caad_sim.core.policy import Control, Plan
from caad_sim.runner.pool import _death, _Garbled, _read_reply, _send_reply, die_with_parent

ND = "__ndarray__"
PLAIN = (str, int, float, bool, type(None))


class PolicyFailed(RuntimeError):
    """The policy's process raised, died, or sent something that is not a Plan or a Control."""


# ------------------------------------------------------------------------------ plain data both ways
def encode(value):
    """A Plan, a Control, or the nested extras of a Plan, as JSON can hold them (arrays tagged)."""
    if isinstance(value, Control):
        return {"control": [float(value.accel), float(value.steer)], "plan": encode(value.plan)}
    if isinstance(value, Plan):
        return {"temporal": encode(np.asarray(value.temporal)), "spatial": encode(np.asarray(value.spatial)),
                "extras": encode({**value.extras, **value.details()})}
    if isinstance(value, np.ndarray | np.generic):
        a = np.asarray(value)
        return {ND: [a.dtype.str, list(a.shape), a.ravel().tolist()]}
    if isinstance(value, dict):
        return {str(k): encode(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [encode(v) for v in value]
    if isinstance(value, PLAIN):
        return value
    raise TypeError(f"a {type(value).__name__} in the policy's output (expected arrays, numbers, text, lists, dicts)")


def decode(tree, what: str = "output"):
    """The inverse of `encode`, trusting nothing: arrays of numbers or of text only (an agent's id is
    text), a Plan's arrays (N, 2)."""
    if isinstance(tree, list):
        return [decode(v, what) for v in tree]
    if not isinstance(tree, dict):
        if not isinstance(tree, PLAIN):
            raise PolicyFailed(f"the policy's {what} holds a value JSON does not give")
        return tree
    if ND in tree:
        dtype, shape, flat = tree[ND]
        dt = np.dtype(str(dtype))
        text = dt.kind == "U" and all(isinstance(v, str) for v in flat)
        if (dt.kind not in "biuf" and not text) or not all(isinstance(n, int) and n >= 0 for n in shape):
            raise PolicyFailed(f"the policy's {what} holds an array of {dt} (expected numbers or text)")
        return np.array(flat, dtype=dt).reshape(shape)
    return {k: decode(v, what) for k, v in tree.items()}


def decode_action(tree) -> Plan | Control:
    def plan(t) -> Plan:
        if not (isinstance(t, dict) and {"temporal", "spatial", "extras"} <= set(t)):
            raise PolicyFailed("the policy returned something that is not a Plan or a Control")
        temporal, spatial, extras = decode(t["temporal"]), decode(t["spatial"]), decode(t["extras"])
        for name, a in (("temporal", temporal), ("spatial", spatial)):
            if not (isinstance(a, np.ndarray) and a.ndim == 2 and a.shape[1] == 2):
                raise PolicyFailed(f"the policy returned a Plan whose {name} is not an (N, 2) array")
        if not isinstance(extras, dict):
            raise PolicyFailed("the policy returned a Plan whose extras are not a mapping")
        return Plan(temporal=temporal, spatial=spatial, extras=extras)

    if isinstance(tree, dict) and "control" in tree:
        c = tree["control"]
        if not (isinstance(c, list) and len(c) == 2 and all(isinstance(v, int | float) for v in c)):
            raise PolicyFailed("the policy returned a Control without two numbers")
        return Control(float(c[0]), float(c[1]), None if tree.get("plan") is None else plan(tree["plan"]))
    return plan(tree)


# ------------------------------------------------------------------------------ the policy's process
def _build(ref: str, checkpoint: str | None):
    """(policy, ["ready", what the worker reads of it]) or (None, the reply that says why not)."""
    from caad_sim.policies.registry import make_policy

    try:
        policy = make_policy(ref, checked=True, checkpoint=checkpoint)
        return policy, ["ready", {"name": str(policy.name), "privileged": bool(policy.privileged),
                                  "uses_observation": bool(getattr(policy, "uses_observation", True)),
                                  "observation_version": str(getattr(policy, "observation_version", OBSERVATION_VERSION))}]
    except SpecError as e:
        return None, ["bad_input", [e.file, e.field, e.expected, None if e.got is None else str(e.got)]]
    except BaseException as e:  # noqa: BLE001 (a constructor may raise anything)
        return None, ["error", short(f"{type(e).__name__}: {e}")]


def _serve(conn, parent_pid: int, ref: str, checkpoint: str | None, magic: bytes) -> None:
    die_with_parent(parent_pid)
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the main process's to handle
    fd = conn.fileno()
    policy, reply = _build(ref, checkpoint)
    _send_reply(fd, magic, reply)
    while policy is not None:
        try:
            request = conn.recv()
        except (EOFError, OSError):
            return  # the worker is gone
        if request is None:
            return
        method, *args = request
        if method == RENEW:  # a fresh instance for each route, as an in-process policy gets
            policy, reply = _build(ref, checkpoint)
            _send_reply(fd, magic, reply)
            continue
        try:
            out = getattr(policy, method)(*args)
            reply = ["done", encode(out) if method == "act" else None]
        except BaseException:  # noqa: BLE001 (policy code: SystemExit and KeyboardInterrupt included)
            reply = ["error", short(traceback.format_exc(limit=4))]
        _send_reply(fd, magic, reply)


RENEW = "__renew__"


class RemotePolicy:
    """The worker's side: the Policy protocol, each call a request to the policy's process."""

    def __init__(self, ref: str, checkpoint: str | None = None):
        ctx = mp.get_context("spawn")
        self.conn, there = ctx.Pipe()
        self.magic, self.buf = b"caad-pol" + os.urandom(8), bytearray()
        self.proc = ctx.Process(target=_serve, args=(there, os.getpid(), ref, checkpoint, self.magic), daemon=True,
                                name="caad-sim-policy")
        self.proc.start()
        there.close()
        os.set_blocking(self.conn.fileno(), False)
        self.key = (ref, checkpoint)
        self._ready(self._reply())

    def _ready(self, reply: list) -> None:
        kind, value = reply
        if kind == "bad_input":
            self.close()
            raise SpecError(*value)
        if kind != "ready" or not isinstance(value, dict):
            self.close()
            raise PolicyFailed(f"the policy's constructor raised {value}")
        self.name, self.privileged = str(value.get("name")), bool(value.get("privileged"))
        self.uses_observation = bool(value.get("uses_observation", True))
        self.observation_version = str(value.get("observation_version", OBSERVATION_VERSION))

    def renew(self) -> RemotePolicy:
        """A fresh policy instance in the same process, for the next route."""
        try:
            self.conn.send((RENEW,))
        except OSError:
            raise PolicyFailed(f"the policy's process died ({_death(self.proc.exitcode)})") from None
        self._ready(self._reply())
        return self

    def _reply(self) -> list:
        while True:
            try:
                reply = _read_reply(self)
            except EOFError:  # its end closed: it died, or is dying
                self.proc.join(2.0)
                raise PolicyFailed(f"the policy's process died ({_death(self.proc.exitcode)})") from None
            except _Garbled as e:
                self.close()
                raise PolicyFailed(str(e).replace("worker", "policy")) from None
            if reply is not None:
                return reply
            ready = wait([self.conn, self.proc.sentinel])
            if self.proc.sentinel in ready and self.conn not in ready:
                self.proc.join(2.0)
                raise PolicyFailed(f"the policy's process died ({_death(self.proc.exitcode)})")

    def _call(self, method: str, *args):
        try:
            self.conn.send((method, *args))
        except OSError:
            self.proc.join(2.0)
            raise PolicyFailed(f"the policy's process died ({_death(self.proc.exitcode)})") from None
        kind, value = self._reply()
        if kind == "error":
            raise PolicyFailed(str(value))
        if kind != "done":
            raise PolicyFailed("the policy's process answered out of turn")
        return value

    def reset(self, episode) -> None:
        self._call("reset", episode)

    def act(self, obs, world=None) -> Plan | Control:
        return decode_action(self._call("act", obs, world))

    def close(self) -> None:
        if self.proc.is_alive():
            self.proc.kill()
        self.proc.join(2.0)
        self.conn.close()

    @property
    def alive(self) -> bool:
        return self.proc.is_alive() and not self.conn.closed


_REMOTE: RemotePolicy | None = None  # one policy process per worker, renewed for each route


def build_policy(ref: str, checkpoint: str | None = None):
    """The policy a route runs: one caad-sim ships, in this process; any other, in its own."""
    global _REMOTE
    from caad_sim.policies.registry import is_shipped, make_policy

    if is_shipped(ref):
        return make_policy(ref, checkpoint=checkpoint)
    if _REMOTE is not None and _REMOTE.alive and _REMOTE.key == (ref, checkpoint):
        return _REMOTE.renew()
    if _REMOTE is not None:
        _REMOTE.close()
    _REMOTE = None
    _REMOTE = RemotePolicy(ref, checkpoint)
    return _REMOTE


