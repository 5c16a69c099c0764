"""Engines: each places the ego, runs the traffic and reports Scenes; none of them scores."""
