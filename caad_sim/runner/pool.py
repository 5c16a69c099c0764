"""A supervised pool of worker processes, one route at a time each.

Unlike `concurrent.futures.ProcessPoolExecutor`, the pool knows which route each worker is running,
so a worker that dies (OOM, a libsumo crash, a policy calling `os._exit`) is charged to its own
route, which is retried once in a fresh worker; a route that runs past its wall-clock limit has its
worker killed; and no worker outlives the main process, however that process ends."""

from __future__ import annotations

import contextlib
import json
import logging
import multiprocessing as mp
import os
import signal
import struct
import sys
import threading
import time
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field
from multiprocessing.connection import Connection, wait
from typing import Any

from caad_sim.core.errors import SpecError, short

STOP_GRACE_S = 2.0  # a stopped worker gets this long to close its recording before SIGKILL
# A worker's start-up (spawn, imports) does not count against its first route's --route-timeout,
# so which routes time out cannot depend on --jobs; a start-up past this is a hang of its own.
STARTUP_LIMIT_S = 300.0
PR_SET_PDEATHSIG = 1
PR_SET_CHILD_SUBREAPER = 36

log = logging.getLogger(__name__)


class WorkerStop(BaseException):
    """Raised in a worker by SIGTERM: the main process is stopping it. Policy code must not swallow it."""


def die_with_parent(parent_pid: int, sig: int = signal.SIGKILL) -> None:
    """Make the calling process receive `sig` when its parent dies, SIGKILL of the parent included.
    Linux: prctl(PR_SET_PDEATHSIG). Elsewhere: a thread that watches the parent's pid."""
    if sys.platform.startswith("linux"):
        import ctypes

        ctypes.CDLL(None, use_errno=True).prctl(PR_SET_PDEATHSIG, int(sig))
    else:
        def watch():
            while os.getppid() == parent_pid:
                time.sleep(0.5)
            os.kill(os.getpid(), sig)

        threading.Thread(target=watch, daemon=True, name="caad-sim-parent-watch").start()
    if os.getppid() != parent_pid:  # the parent died before the prctl took effect
        os.kill(os.getpid(), sig)


def _stop(*_):
    raise WorkerStop()


def _stop_again(unraisable) -> None:
    """sys.unraisablehook of a worker: a stop that landed where Python ignores exceptions (a weakref
    callback or a __del__; most often an import's module lock, as a worker imports a library at its
    first use of it) is raised again a millisecond later, once that code has returned (a timer: a
    signal sent from here would land in the hook, which ignores exceptions too), instead of being
    printed and lost. Anything else is reported as Python does."""
    if isinstance(unraisable.exc_value, WorkerStop):
        signal.signal(signal.SIGALRM, _stop)
        signal.setitimer(signal.ITIMER_REAL, 0.001)
        return
    sys.__unraisablehook__(unraisable)


def _prctl(option: int, value: int) -> None:
    if sys.platform.startswith("linux"):
        import ctypes

        ctypes.CDLL(None, use_errno=True).prctl(option, value)


def _children(pid: int) -> set[int]:
    """The direct children of `pid` (Linux /proc; empty elsewhere)."""
    out: set[int] = set()
    try:
        for task in os.listdir(f"/proc/{pid}/task"):
            with open(f"/proc/{pid}/task/{task}/children") as f:
                out.update(int(c) for c in f.read().split())
    except OSError:
        pass
    return out


def _kill_group(pgid: int) -> None:
    """SIGKILL a worker's process group: what policy code started dies with its worker."""
    with contextlib.suppress(ProcessLookupError, PermissionError):
        os.killpg(pgid, signal.SIGKILL)


def _reap_orphans(keep: set[int]) -> None:
    """SIGKILL and reap the children of this process that it did not start itself: processes that
    policy code started, left its worker's group (setsid) and were handed to this process (a child
    subreaper) when their worker died. Repeated while their own children arrive the same way."""
    for _ in range(8):
        orphans = _children(os.getpid()) - keep
        if not orphans:
            return
        for pid in orphans:
            try:
                os.kill(pid, signal.SIGKILL)
                os.waitpid(pid, 0)
            except (ProcessLookupError, ChildProcessError, PermissionError):
                pass


MAX_REPLY = 1 << 30  # bytes of one reply; more is not a reply of ours


def _plain(value):
    """`value` as JSON can hold it: a SpecError's `got` may be any object."""
    return value if isinstance(value, str | int | float | bool | type(None)) else repr(value)


def _send_reply(fd: int, magic: bytes, reply: list) -> None:
    """One reply as JSON in a frame (magic, length, body): the main process never unpickles what a
    worker, where policy code runs, sends it, and it can tell a reply from bytes policy code wrote."""
    body = json.dumps(reply, default=lambda o: o.item() if hasattr(o, "item") else o.tolist()).encode()
    view = memoryview(magic + struct.pack("!Q", len(body)) + body)
    while view:
        view = view[os.write(fd, view):]


def _worker_main(conn, parent_pid: int, work: Callable, magic: bytes) -> None:
    die_with_parent(parent_pid)
    with contextlib.suppress(OSError):
        os.setpgid(0, 0)  # a group of its own, so that its policy's processes can be ended with it
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the main process's to handle, not ours
    signal.signal(signal.SIGTERM, _stop)
    sys.unraisablehook = _stop_again
    try:
        _send_reply(conn.fileno(), magic, ["ready", None])  # imported and set up: its routes' clocks start now
        while True:
            task = conn.recv()
            if task is None:
                return
            try:
                call = task[0] if isinstance(task[0], Call) else None
                reply = ["done", call.fn(*call.args) if call else work(*task)]
            except SpecError as e:
                reply = ["bad_input", [e.file, e.field, e.expected, _plain(e.got)]]
            except Exception as e:  # a bug outside the episode loop: that route's crash, not the run's
                reply = ["error", short(f"{type(e).__name__}: {e}")]
            _send_reply(conn.fileno(), magic, reply)
    except (WorkerStop, EOFError, BrokenPipeError, KeyboardInterrupt):
        return  # stopped, or the main process is gone: quietly


class _Garbled(Exception):
    """The bytes from a worker are not a reply of ours."""


def _read_reply(w, read: bool = True) -> list | None:
    """The worker's next reply once all of it has arrived (None until then; EOFError when its end
    closed). Reads without blocking, so a worker that writes half a frame cannot stall the main
    process; bytes after the reply stay for the next call."""
    while read:
        try:
            chunk = os.read(w.conn.fileno(), 1 << 20)
        except BlockingIOError:
            break
        if not chunk:
            if not w.buf:
                raise EOFError
            break
        w.buf += chunk
    head = len(w.magic) + 8
    if w.buf[:len(w.magic)] != w.magic[:len(w.buf)]:
        raise _Garbled("bytes that are not a caad-sim reply arrived on the worker's result pipe")
    if len(w.buf) < head:
        return None
    (size,) = struct.unpack("!Q", bytes(w.buf[len(w.magic):head]))
    if size > MAX_REPLY:
        raise _Garbled(f"a reply of {size} bytes (more than {MAX_REPLY}) was announced on the worker's result pipe")
    if len(w.buf) < head + size:
        return None
    body, w.buf = bytes(w.buf[head:head + size]), w.buf[head + size:]
    try:
        reply = json.loads(body)
    except (ValueError, RecursionError):
        raise _Garbled("a reply that is not JSON arrived on the worker's result pipe") from None
    if not (isinstance(reply, list) and len(reply) == 2 and reply[0] in ("ready", "done", "bad_input", "error")):
        raise _Garbled("a reply of another shape than caad-sim's arrived on the worker's result pipe")
    return reply


@dataclass(frozen=True)
class Call:
    """A task that runs `fn(*args)` in a worker instead of the pool's work (a policy check, say)."""
    id: str
    fn: Callable
    args: tuple = ()


@dataclass
class _Worker:
    proc: Any  # a multiprocessing context's Process (its pid and sentinel are set once started)
    conn: Connection
    magic: bytes = b""
    buf: bytearray = field(default_factory=bytearray)
    routes_done: int = 0
    task: tuple | None = None  # (task, attempt) it runs
    started: float | None = None  # when its route's clock started (None until the worker is ready)
    ready: bool = False
    spawned: float = field(default_factory=time.monotonic)


@dataclass
class Outcome:
    """What became of one task (a route repetition): a payload from the worker, or why there is none."""
    task: Any
    payload: dict | None = None
    died: str = ""  # how the worker died, twice (the route was retried once)
    timed_out: float = 0.0  # the wall-clock limit it ran past
    error: str = ""  # an exception outside the episode loop
    garbled: str = ""  # the worker's result pipe carried bytes that were not its reply (policy code wrote there)


class WorkerPool:
    def __init__(self, work: Callable | None, jobs: int, route_timeout: float | None = None,
                 routes_per_worker: int | None = None):
        self.work, self.jobs, self.route_timeout = work, max(1, jobs), route_timeout
        self.routes_per_worker = routes_per_worker
        self.ctx = mp.get_context("spawn")
        self.workers: list[_Worker] = []
        # what this process had started before the pool: never taken for a worker's orphan
        self._before = _children(os.getpid())
        _prctl(PR_SET_CHILD_SUBREAPER, 1)  # orphans of the workers come here, not to init

    def _start(self) -> _Worker:
        here, there = self.ctx.Pipe()
        magic = b"caad-sim" + os.urandom(8)
        # not daemonic, so that it may start a policy's process (runner/policy_process.py); the pool
        # itself ends every worker (close(), the parent-death signal), not multiprocessing's atexit
        proc = self.ctx.Process(target=_worker_main, args=(there, os.getpid(), self.work, magic), daemon=False,
                                name="caad-sim-worker")
        # born ignoring Ctrl-C (SIG_IGN survives exec), so that one during its imports prints nothing
        main = threading.current_thread() is threading.main_thread()
        previous = signal.signal(signal.SIGINT, signal.SIG_IGN) if main else None
        try:
            proc.start()
        finally:
            if main:
                signal.signal(signal.SIGINT, previous)
        there.close()
        assert proc.pid is not None  # started
        with contextlib.suppress(OSError):
            os.setpgid(proc.pid, proc.pid)  # both sides set it: whichever runs first wins the race
        self._before.discard(proc.pid)
        os.set_blocking(here.fileno(), False)
        w = _Worker(proc, here, magic)
        self.workers.append(w)
        return w

    def _halt(self, workers: list[_Worker], polite: bool) -> None:
        """Stop `workers` (asked to finish, or SIGTERM: WorkerStop writes a recording's footer),
        SIGKILL those still alive after the grace period, and forget them."""
        for w in workers:
            if w in self.workers:
                self.workers.remove(w)
            if w.proc.is_alive():
                if not polite:
                    w.proc.terminate()
                else:
                    with contextlib.suppress(OSError):
                        w.conn.send(None)
        deadline = time.monotonic() + STOP_GRACE_S
        for w in workers:
            w.proc.join(max(0.0, deadline - time.monotonic()))
            if w.proc.is_alive():
                w.proc.kill()
                w.proc.join(STOP_GRACE_S)
            _kill_group(w.proc.pid)
            w.conn.close()

    def close(self) -> None:
        self._halt(list(self.workers), polite=False)
        _reap_orphans(self._before | _tracker_pid())

    def _deadline(self, w: _Worker) -> float:
        if w.ready and w.started is not None:
            return w.started + (self.route_timeout or 0.0)
        return w.spawned + STARTUP_LIMIT_S

    def call(self, fn: Callable, args: tuple, name: str) -> Outcome:
        """`fn(*args)` in one of the pool's workers, supervised as a route is (a death retried once,
        `route_timeout` applied); the worker stays for the routes that follow."""
        outcomes: list[Outcome] = []
        self.run([Call(name, fn, args)], (), outcomes.append, keep=True)
        return outcomes[0]

    def run(self, tasks: list, args: tuple, on_outcome: Callable[[Outcome], None], keep: bool = False) -> None:  # noqa: C901 (the supervision loop in one place)
        """Run `work(task, *args)` for every task (anything with an `id` to name it in messages);
        call `on_outcome` in the main process as each ends, in the order they end. A SpecError
        raised in a worker stops the run and is re-raised. `keep`: the workers stay for a next
        `run` when this one ends well (they are always stopped when it raises)."""
        queue = deque((t, 0) for t in tasks)
        ok = False
        try:
            while queue or any(w.task for w in self.workers):
                while queue and (idle := next((w for w in self.workers if not w.task), None)
                                 or (self._start() if len(self.workers) < self.jobs else None)):
                    task = queue.popleft()
                    try:
                        idle.conn.send((task[0], *args))
                    except OSError:  # it died while idle: nothing to charge, a fresh one takes the route
                        queue.appendleft(task)
                        self._halt([idle], polite=False)
                        continue
                    idle.task, idle.started = task, time.monotonic() if idle.ready else None
                busy = [w for w in self.workers if w.task]
                timeout = None
                if self.route_timeout:
                    timeout = max(0.0, min(self._deadline(w) for w in busy) - time.monotonic())
                ready = set(wait([w.conn for w in busy] + [w.proc.sentinel for w in busy], timeout))
                for w in busy:
                    assert w.task is not None  # busy
                    task, attempt = w.task
                    if w.conn in ready:
                        try:
                            reply = _read_reply(w)
                        except (EOFError, OSError):
                            reply = None  # it died while answering
                        except _Garbled as e:
                            self._halt([w], polite=False)
                            on_outcome(Outcome(task, garbled=str(e)))
                            continue
                        if reply is not None and reply[0] == "ready":
                            w.ready, w.started = True, time.monotonic()
                            try:
                                reply = _read_reply(w, read=False)  # its answer may have come in the same read
                            except _Garbled as e:
                                self._halt([w], polite=False)
                                on_outcome(Outcome(task, garbled=str(e)))
                                continue
                            if reply is None:
                                continue
                        if reply is not None:
                            kind, value = reply
                            w.task, w.routes_done = None, w.routes_done + 1
                            if kind == "bad_input":
                                raise SpecError(*value)
                            on_outcome(Outcome(task, payload=value) if kind == "done" else Outcome(task, error=value))
                            if self.routes_per_worker and w.routes_done >= self.routes_per_worker:
                                self._halt([w], polite=True)
                            continue
                        if w.proc.sentinel not in ready and w.proc.is_alive():
                            continue  # part of a reply: the rest comes with the next wait
                    if w.conn in ready or w.proc.sentinel in ready:
                        w.proc.join(STOP_GRACE_S)
                        how = _death(w.proc.exitcode)
                        self._halt([w], polite=False)
                        if attempt == 0 and not isinstance(task, Call):  # a check is not retried: it decides
                            log.warning(f"route {task.id}: the worker process died ({how}); retrying it once in a fresh worker")
                            queue.appendleft((task, 1))
                        else:
                            on_outcome(Outcome(task, died=how))
                    elif not w.ready and time.monotonic() - w.spawned >= STARTUP_LIMIT_S:
                        self._halt([w], polite=False)
                        on_outcome(Outcome(task, died=f"its start-up took more than {STARTUP_LIMIT_S:g} s"))
                    elif self.route_timeout and w.ready and time.monotonic() >= self._deadline(w):
                        self._halt([w], polite=False)
                        on_outcome(Outcome(task, timed_out=self.route_timeout))
            ok = True
        finally:
            if not (keep and ok):
                self.close()


def _tracker_pid() -> set[int]:
    """multiprocessing's resource tracker, a child of this process that is not an orphan."""
    from multiprocessing import resource_tracker

    pid = getattr(resource_tracker._resource_tracker, "_pid", None)
    return {pid} if pid else set()


def _death(exitcode: int | None) -> str:
    if exitcode is None:
        return "no exit status"
    if exitcode < 0:
        try:
            return f"killed by {signal.Signals(-exitcode).name}"
        except ValueError:
            return f"killed by signal {-exitcode}"
    return f"exit status {exitcode}"


class WorkFailed(RuntimeError):
    """An item of `supervised_map` that gave no result; the message says why, in one line."""


@dataclass(frozen=True)
class Job:
    """One item of `supervised_map`, named for the pool's messages."""
    id: str
    value: object


def _apply(fn: Callable, job: Job, *args):
    return fn(job.value, *args)


def supervised_map(fn: Callable, items: list, args: tuple, jobs: int, on_result: Callable,
                   timeout: float | None = None, name: Callable = str) -> None:
    """`fn(item, *args)` for each item on the supervised pool (a dead worker retried once, a hang
    past `timeout` stopped, no process left behind, SIGTERM and Ctrl-C stopping at once): the work
    of `collect` and `pdms`. Calls `on_result(item, result, error)` in this process as each ends,
    `error` an exception when the item gave no result; a SpecError (bad input) is raised at once."""
    import functools

    def done(o: Outcome) -> None:
        item = o.task.value
        if o.payload is not None or not (o.died or o.timed_out or o.error):
            on_result(item, o.payload, None)
        elif o.timed_out:
            on_result(item, None, WorkFailed(f"it ran past its wall-clock limit of {o.timed_out:g} s; its worker "
                                             "was stopped"))
        else:
            on_result(item, None, WorkFailed(f"the worker process died twice ({o.died})" if o.died else o.error))

    pool = WorkerPool(functools.partial(_apply, fn), jobs=min(max(1, jobs), max(1, len(items))), route_timeout=timeout)
    pool.run([Job(name(item), item) for item in items], args, done)
