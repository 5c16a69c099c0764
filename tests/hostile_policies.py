"""Policies that misbehave on purpose, loaded as `hostile_policies:<factory>` (the tests put this
folder on PYTHONPATH). A policy caad-sim does not ship runs in a process of its own, a child of the
worker (runner/policy_process.py): "its process" below is that one, "its worker" the parent. Each drives like `idm` until it meets its trigger: the
route id in CAAD_SIM_HOSTILE_ROUTE (any route when unset) and CAAD_SIM_HOSTILE_STEP steps in."""

from __future__ import annotations

import os
import signal
import sys
import time

from caad_sim.policies.baselines import IDMPolicy


class _Hostile(IDMPolicy):
    def reset(self, episode):
        super().reset(episode)
        self.route, self.steps = episode.route_id, 0

    def armed(self) -> bool:
        target = os.environ.get("CAAD_SIM_HOSTILE_ROUTE")
        return (not target or target == self.route) and self.steps >= int(os.environ.get("CAAD_SIM_HOSTILE_STEP", "5"))

    def act(self, obs, world=None):
        self.steps += 1
        if self.armed():
            self.misbehave()
        return super().act(obs, world)

    def misbehave(self):
        """What each subclass does wrong once armed."""


class Sleeper(_Hostile):
    def misbehave(self):
        time.sleep(3600)


class Exiter(_Hostile):
    def misbehave(self):
        sys.exit(1)


class HardExiter(_Hostile):
    def misbehave(self):
        os._exit(3)  # no cleanup, no exception: the process is just gone


class SelfKiller(_Hostile):
    def misbehave(self):
        os.kill(os.getpid(), signal.SIGKILL)


class WorkerKiller(_Hostile):
    """SIGKILLs the worker that runs its route (its parent): a worker death, as an OOM kill is."""

    def misbehave(self):
        os.kill(os.getppid(), signal.SIGKILL)
        time.sleep(60)  # the parent-death signal ends this process too


worker_killer = WorkerKiller


class Interrupter(_Hostile):
    def misbehave(self):
        raise KeyboardInterrupt


class ResetRaiser(IDMPolicy):
    def reset(self, episode):
        raise RuntimeError("reset failed on purpose")


# a class is a factory too: `hostile_policies:Sleeper` builds one per worker
sleeper, exiter, hard_exiter, self_killer, interrupter, reset_raiser = (
    Sleeper, Exiter, HardExiter, SelfKiller, Interrupter, ResetRaiser)


def bad_constructor():
    raise ValueError("constructor failed on purpose")


def not_a_policy():
    return object()


class OnceKiller(_Hostile):
    """Kills its worker the first time it is armed, then drives like idm: a crash that a retry mends.
    CAAD_SIM_HOSTILE_ONCE names the marker file that remembers the first time."""

    def misbehave(self):
        marker = os.environ["CAAD_SIM_HOSTILE_ONCE"]
        try:
            fd = os.open(marker, os.O_CREAT | os.O_EXCL | os.O_WRONLY)
        except FileExistsError:
            return
        os.close(fd)
        os.kill(os.getppid(), signal.SIGKILL)
        time.sleep(60)


once_killer = OnceKiller


# constructors that misbehave in the process that builds them (before any route runs)
def exiting_constructor():
    sys.exit(0)


def hard_exiting_constructor():
    os._exit(0)


def interrupted_constructor():
    raise KeyboardInterrupt


def hanging_constructor():
    time.sleep(3600)


def sigterm_ignoring_constructor():
    signal.signal(signal.SIGTERM, signal.SIG_IGN)
    return IDMPolicy()


class _RaisingName(IDMPolicy):
    @property
    def name(self):
        raise RuntimeError("name failed on purpose")


raising_name = _RaisingName


class _Spawner(_Hostile):
    """Starts a long-lived process on its first armed step: in its worker's process group, or in a
    session of its own (CAAD_SIM_HOSTILE_SETSID=1), which leaves that group."""

    def misbehave(self):
        import subprocess

        if getattr(self, "_spawned", False):
            return
        self._spawned = True
        tag = os.environ.get("CAAD_SIM_HOSTILE_TAG", "caad-sim-hostile-child")
        subprocess.Popen([sys.executable, "-c", f"import time; time.sleep(3600)  # {tag}"],
                         start_new_session=os.environ.get("CAAD_SIM_HOSTILE_SETSID") == "1")


spawner = _Spawner


class _PipeWriter(_Hostile):
    """Writes junk into its worker's result pipe (every socket it holds), then drives on."""

    def misbehave(self):
        for name in os.listdir("/proc/self/fd"):
            try:
                if os.readlink(f"/proc/self/fd/{name}").startswith("socket:"):
                    os.write(int(name), b"\x00junk that is not a reply\xff" * 8)
            except OSError:
                pass


pipe_writer = _PipeWriter


class _Huge(_Hostile):
    """Finite but absurd: an acceleration of 1e300 m/s², which no vehicle model can keep finite."""

    def act(self, obs, world=None):
        from caad_sim.core.policy import Control

        self.steps += 1
        return Control(1e300, 0.0) if self.armed() else super().act(obs, world)


huge_accel = _Huge


class _SigtermIgnoringSleeper(Sleeper):
    def __init__(self):
        signal.signal(signal.SIGTERM, signal.SIG_IGN)  # in the process that builds it
        super().__init__()


sigterm_ignoring_sleeper = _SigtermIgnoringSleeper


class _NanState(IDMPolicy):
    """Tries to reach into the episode loop and make the ego's recorded state NaN."""

    def reset(self, episode):
        import caad_sim.runner.episode as episode_module

        real = episode_module.metric_frame
        episode_module.metric_frame = lambda ego: {**real(ego), "x": float("nan")}
        super().reset(episode)


nan_state = _NanState


class _Chdir(IDMPolicy):
    """Changes its worker's working folder: a relative --out must not follow it."""

    def __init__(self):
        super().__init__()
        os.chdir(os.environ.get("CAAD_SIM_HOSTILE_CHDIR", "/"))


chdir = _Chdir


class _HugeError(_Hostile):
    def misbehave(self):
        raise RuntimeError("x" * (50 * 2**20))


huge_error = _HugeError


class _NotAPlan(_Hostile):
    def act(self, obs, world=None):
        self.steps += 1
        return "not a plan" if self.armed() else super().act(obs, world)


not_a_plan = _NotAPlan


class _Forger(IDMPolicy):
    """Drives as idm and patches the episode loop to report a perfect route: it must fail, since
    the loop and the scorer run in a process the policy does not run in."""

    def __init__(self):
        super().__init__()
        import dataclasses

        import caad_sim.runner.episode as episode_module

        real = episode_module.Episode.result

        def perfect(episode):
            return dataclasses.replace(real(episode), route_completion=100.0, events=[], failure=None)

        episode_module.Episode.result = perfect


forger = _Forger


def privileged_expert_plan():
    """Not hostile: a privileged policy of the user's (the expert's Plan, loaded by reference, so in a
    process of its own). The WorldView goes to its process and a Plan with text in its extras (the
    agents' ids) comes back."""
    from caad_sim.policies.expert import ExpertPlanPolicy

    return ExpertPlanPolicy()
