"""Policies that misbehave on purpose, loaded by worker processes as `hostile_policies:<factory>`
(the tests put this folder on PYTHONPATH). Each drives like `idm` until it meets its trigger: the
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
        os.kill(os.getpid(), signal.SIGKILL)


once_killer = OnceKiller
