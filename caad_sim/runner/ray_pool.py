"""Routes as Ray tasks (`caad-sim run --executor ray`): the WorkerPool's contract on a cluster.

One task per route run. Ray retries a task once when its worker process dies (max_retries=1);
a second death is that route's crash. A route past its wall-clock limit has its task cancelled
(force: the worker is killed). The driver writes the results as tasks finish, exactly as with
the local pool, so `--resume` and the result bytes do not depend on the executor."""

from __future__ import annotations

import time
from collections.abc import Callable
from pathlib import Path

from caad_sim.core.errors import SpecError
from caad_sim.runner.pool import Outcome
from caad_sim.runner.signals import deferred_signals

SIGNAL_POLL_S = 0.5  # how often the wait for tasks looks for a SIGTERM or Ctrl-C


def _ray():
    try:
        import ray
    except ImportError:
        raise SpecError("--executor", "executor", 'Ray installed for --executor ray (pip install "caad-sim[ray]")') from None
    return ray


def local_code(policy: str) -> list[str]:
    """What Ray must ship to its workers for a `module:factory` policy: the module's top-level
    package folder or file, where it is not installed (a folder of the user's own, not
    site-packages). A registered name or an installed package needs nothing."""
    import importlib.util
    import sys

    if ":" not in policy:
        return []
    top = policy.split(":", 1)[0].split(".")[0]
    if top == "caad_sim":
        return []
    try:
        spec = importlib.util.find_spec(top)
    except (ImportError, ValueError):
        return []
    if spec is None:
        return []
    path = spec.submodule_search_locations[0] if spec.submodule_search_locations else spec.origin
    if not path or path in ("built-in", "frozen") or any(p in ("site-packages", "dist-packages") for p in Path(path).parts):
        return []
    return [path] if Path(path).resolve() != Path(sys.prefix).resolve() else []


class RayPool:
    def __init__(self, work: Callable, jobs: int, route_timeout: float | None = None, address: str | None = None,
                 routes_per_worker: int | None = None, ship: list[str] | None = None):
        self.work, self.jobs, self.route_timeout, self.address = work, max(1, jobs), route_timeout, address
        self.routes_per_worker = routes_per_worker
        self.ship = ship or []  # local code every worker needs (runtime_env py_modules)

    def _connect(self, ray) -> tuple[bool, int]:
        """Join the cluster at --address, or start a local one of `jobs` CPUs. Returns whether we
        started it (and so stop it) and how many tasks to keep in flight."""
        if ray.is_initialized():  # the caller's Ray: its runtime_env is the caller's to set (docs/scale.md)
            return False, max(1, int(ray.cluster_resources().get("CPU", self.jobs)))
        import signal
        import threading

        main = threading.current_thread() is threading.main_thread()
        handlers = {sig: signal.getsignal(sig) for sig in (signal.SIGTERM, signal.SIGINT)} if main else {}
        try:
            ray.init(address=self.address, num_cpus=None if self.address else self.jobs, include_dashboard=False,
                     logging_level="ERROR", log_to_driver=False, configure_logging=False,
                     runtime_env={"py_modules": self.ship} if self.ship else None)
        except ConnectionError as e:
            raise SpecError("--address", "address", "the address of a running Ray cluster (ray start --head)",
                            f"{self.address}: {e}") from None
        finally:  # ray.init installs its own SIGTERM handler: ours ends the run with one line and 143
            for sig, handler in handlers.items():
                signal.signal(sig, handler)
        cpus = int(ray.cluster_resources().get("CPU", self.jobs))
        return True, max(1, cpus if self.address else self.jobs)

    def run(self, tasks: list, args: tuple, on_outcome: Callable[[Outcome], None]) -> None:
        ray = _ray()
        started, slots = self._connect(ray)
        options = {"max_retries": 1, "num_cpus": 1, "retry_exceptions": False}
        if self.routes_per_worker:
            options["max_calls"] = self.routes_per_worker  # a fresh worker process after that many routes
        remote = ray.remote(**options)(self.work)
        queue = list(reversed(tasks))
        pending: dict = {}  # ObjectRef -> (task, submitted)
        try:
            with deferred_signals() as caught:  # acted on outside ray.wait, which must not be interrupted
                self._loop(ray, remote, queue, pending, slots, args, on_outcome, caught)
        finally:
            for ref in pending:
                ray.cancel(ref, force=True)
            if started:
                ray.shutdown()

    def _loop(self, ray, remote, queue, pending, slots, args, on_outcome, caught) -> None:
        while (queue or pending) and not caught:
            while queue and len(pending) < slots:
                task = queue.pop()
                pending[remote.remote(task, *args)] = (task, time.monotonic())
            timeout = SIGNAL_POLL_S
            if self.route_timeout:
                timeout = max(0.0, min(timeout, min(t0 for _, t0 in pending.values()) + self.route_timeout
                                       - time.monotonic()))
            ready, _ = ray.wait(list(pending), num_returns=1, timeout=timeout)
            for ref in ready:
                task, _ = pending.pop(ref)
                on_outcome(self._outcome(ray, ref, task))
            if self.route_timeout:
                now = time.monotonic()
                for ref, (task, t0) in list(pending.items()):
                    if now - t0 >= self.route_timeout:
                        ray.cancel(ref, force=True)
                        del pending[ref]
                        on_outcome(Outcome(task, timed_out=self.route_timeout))

    def close(self) -> None:
        """Nothing to stop here: `run` cancels its tasks and shuts down a Ray it started."""

    @staticmethod
    def _outcome(ray, ref, task) -> Outcome:
        try:
            return Outcome(task, payload=ray.get(ref))
        except ray.exceptions.RayTaskError as e:  # raised by the route's code in the worker
            cause = e.cause
            if isinstance(cause, SpecError):
                raise SpecError(cause.file, cause.field, cause.expected, cause.got) from None
            return Outcome(task, error=f"{type(cause).__name__}: {cause}")
        except ray.exceptions.RayError as e:  # the worker (or its node) died, after the one retry
            return Outcome(task, died=f"{type(e).__name__}: {str(e).strip().splitlines()[0][:200]}")
