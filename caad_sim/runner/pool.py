"""A supervised pool of worker processes, one route at a time each.

Unlike `concurrent.futures.ProcessPoolExecutor`, the pool knows which route each worker is running,
so a worker that dies (OOM, a libsumo crash, a policy calling `os._exit`) is charged to its own
route, which is retried once in a fresh worker; a route that runs past its wall-clock limit has its
worker killed; and no worker outlives the main process, however that process ends."""

from __future__ import annotations

import logging
import multiprocessing as mp
import os
import signal
import sys
import threading
import time
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass
from multiprocessing.connection import wait

from caad_sim.scenario.errors import SpecError

STOP_GRACE_S = 2.0  # a stopped worker gets this long to close its recording before SIGKILL
PR_SET_PDEATHSIG = 1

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


def _worker_main(conn, parent_pid: int, work: Callable) -> None:
    die_with_parent(parent_pid)
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the main process's to handle, not ours
    signal.signal(signal.SIGTERM, _stop)
    try:
        while True:
            task = conn.recv()
            if task is None:
                return
            try:
                reply = ("done", work(*task))
            except SpecError as e:
                reply = ("bad_input", e)
            except Exception as e:  # a bug outside the episode loop: that route's crash, not the run's
                reply = ("error", f"{type(e).__name__}: {e}")
            conn.send(reply)
    except (WorkerStop, EOFError, BrokenPipeError, KeyboardInterrupt):
        return  # stopped, or the main process is gone: quietly


@dataclass
class _Worker:
    proc: mp.process.BaseProcess
    conn: object
    routes_done: int = 0
    task: tuple | None = None  # (task, attempt) it runs
    started: float = 0.0


@dataclass
class Outcome:
    """What became of one task (a route repetition): a payload from the worker, or why there is none."""
    task: object
    payload: dict | None = None
    died: str = ""  # how the worker died, twice (the route was retried once)
    timed_out: float = 0.0  # the wall-clock limit it ran past
    error: str = ""  # an exception outside the episode loop


class WorkerPool:
    def __init__(self, work: Callable, jobs: int, route_timeout: float | None = None,
                 routes_per_worker: int | None = None):
        self.work, self.jobs, self.route_timeout = work, max(1, jobs), route_timeout
        self.routes_per_worker = routes_per_worker
        self.ctx = mp.get_context("spawn")
        self.workers: list[_Worker] = []

    def _start(self) -> _Worker:
        here, there = self.ctx.Pipe()
        proc = self.ctx.Process(target=_worker_main, args=(there, os.getpid(), self.work), daemon=True,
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
        w = _Worker(proc, here)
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
                    try:
                        w.conn.send(None)
                    except OSError:
                        pass
        deadline = time.monotonic() + STOP_GRACE_S
        for w in workers:
            w.proc.join(max(0.0, deadline - time.monotonic()))
            if w.proc.is_alive():
                w.proc.kill()
                w.proc.join(STOP_GRACE_S)
            w.conn.close()

    def close(self) -> None:
        self._halt(list(self.workers), polite=False)

    def run(self, tasks: list, args: tuple, on_outcome: Callable[[Outcome], None]) -> None:
        """Run `work(task, *args)` for every task (anything with an `id` to name it in messages);
        call `on_outcome` in the main process as each ends, in the order they end. A SpecError
        raised in a worker stops the run and is re-raised."""
        queue = deque((t, 0) for t in tasks)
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
                    idle.task, idle.started = task, time.monotonic()
                busy = [w for w in self.workers if w.task]
                timeout = None
                if self.route_timeout:
                    timeout = max(0.0, min(w.started + self.route_timeout for w in busy) - time.monotonic())
                ready = set(wait([w.conn for w in busy] + [w.proc.sentinel for w in busy], timeout))
                for w in busy:
                    task, attempt = w.task
                    if w.conn in ready:
                        try:
                            kind, value = w.conn.recv()
                        except (EOFError, OSError):
                            kind = None  # it died while answering
                        if kind is not None:
                            w.task, w.routes_done = None, w.routes_done + 1
                            if kind == "bad_input":
                                raise value
                            on_outcome(Outcome(task, payload=value) if kind == "done" else Outcome(task, error=value))
                            if self.routes_per_worker and w.routes_done >= self.routes_per_worker:
                                self._halt([w], polite=True)
                            continue
                    if w.conn in ready or w.proc.sentinel in ready:
                        w.proc.join(STOP_GRACE_S)
                        how = _death(w.proc.exitcode)
                        self._halt([w], polite=False)
                        if attempt == 0:
                            log.warning(f"route {task.id}: the worker process died ({how}); retrying it once in a fresh worker")
                            queue.appendleft((task, 1))
                        else:
                            on_outcome(Outcome(task, died=how))
                    elif self.route_timeout and time.monotonic() - w.started >= self.route_timeout:
                        self._halt([w], polite=False)
                        on_outcome(Outcome(task, timed_out=self.route_timeout))
        finally:
            self.close()


def _death(exitcode: int | None) -> str:
    if exitcode is None:
        return "no exit status"
    if exitcode < 0:
        try:
            return f"killed by {signal.Signals(-exitcode).name}"
        except ValueError:
            return f"killed by signal {-exitcode}"
    return f"exit status {exitcode}"


def _die_with(parent_pid: int) -> None:
    die_with_parent(parent_pid)


def spawned_map(fn: Callable, items: list, args: tuple, jobs: int):
    """`fn(item, *args)` for each item in `jobs` spawned processes that die with this one, for
    work that needs no per-route supervision (collecting data, open-loop logs and scores). Yields
    (item, result, exception) as each finishes; a SpecError (bad input) is raised at once."""
    import concurrent.futures as cf

    ctx = mp.get_context("spawn")
    with cf.ProcessPoolExecutor(max_workers=max(1, jobs), mp_context=ctx, initializer=_die_with,
                                initargs=(os.getpid(),)) as pool:
        futures = {pool.submit(fn, item, *args): item for item in items}
        for fut in cf.as_completed(futures):
            try:
                yield futures[fut], fut.result(), None
            except SpecError:
                raise
            except Exception as e:  # noqa: BLE001 (a route's failure is reported, the others go on)
                yield futures[fut], None, e
