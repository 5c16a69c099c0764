"""What watches an episode from outside (the Rerun recorder, a test's probe): hooks the episode
loop calls, each optional."""

from __future__ import annotations


class EpisodeObserver:
    """Hooks for recorders (Rerun); every method is optional."""

    def on_reset(self, entry, map_data, route, scene) -> None: ...

    def on_step(self, scene, plan, events, completion: float, penalty: float) -> None: ...

    def on_plan(self, scene, plan) -> None:
        """The plan (or None) the policy made from `scene`."""

    def on_end(self, result) -> None:
        """The route's EpisodeResult (runner/episode.py)."""
