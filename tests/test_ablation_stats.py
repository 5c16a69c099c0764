"""The ablation's statistics (tools/ablation.py): the hierarchical bootstrap resamples training
seeds, run seeds and routes as the runs were made, and a paper's ordering is supported only when
its interval lies above 0 and every training seed agrees, on constructed tables."""

import numpy as np
import procs  # noqa: F401  (puts tools/ on the path)
from ablation import claim_verdict, hierarchical_bootstrap

rng = np.random.default_rng(7)


def table(seed_means, runs=3, routes=54, route_sd=20.0, run_sd=5.0):
    """(training seeds, run seeds, routes): each seed's level, route effects shared by every run, run noise."""
    route = rng.normal(0.0, route_sd, routes)
    return np.array([[m + route + rng.normal(0.0, run_sd, routes) for _ in range(runs)] for m in seed_means])


def flat_interval(t):
    """The former interval: the runs resampled as if exchangeable, then the routes."""
    runs = t.reshape(-1, t.shape[-1])
    r = np.random.default_rng(0)
    means = [runs[r.integers(len(runs), size=len(runs))][:, r.integers(runs.shape[1], size=runs.shape[1])].mean()
             for _ in range(2000)]
    return np.percentile(means, 2.5), np.percentile(means, 97.5)


def test_a_dominant_training_seed_widens_the_interval_past_the_flat_bootstraps():
    t = table([80.0, 30.0])  # seed 1 did not converge, as in docs/ablation.md
    lo, hi = hierarchical_bootstrap(t)
    flo, fhi = flat_interval(t)
    assert lo <= t.mean() <= hi
    assert hi - lo > 1.3 * (fhi - flo)
    # a resample draws seed 0 twice (or seed 1 twice) half the time: the interval reaches each seed's own level
    assert lo < 33.0 and hi > 75.0


def test_equal_seeds_give_about_the_flat_interval_and_the_same_numbers_for_a_seed():
    t = table([60.0, 60.0, 60.0])
    lo, hi = hierarchical_bootstrap(t)
    flo, fhi = flat_interval(t)
    assert 0.5 < (hi - lo) / (fhi - flo) < 2.0
    assert hierarchical_bootstrap(t, seed=3) == hierarchical_bootstrap(t, seed=3)


def test_the_verdicts():
    assert claim_verdict(table([6.0, 5.0, 7.0], route_sd=2.0, run_sd=1.0))["verdict"] == "supported"
    assert claim_verdict(table([-6.0, -5.0, -7.0], route_sd=2.0, run_sd=1.0))["verdict"] == "contradicted"
    # a large mean that one training seed disagrees with is not support
    mixed = claim_verdict(table([12.0, 12.0, -1.0], route_sd=2.0, run_sd=1.0))
    assert mixed["mean"] > 0 and mixed["per_seed"][2] < 0 and mixed["verdict"] == "inconclusive"
    assert claim_verdict(np.zeros((2, 3, 54)))["verdict"] == "inconclusive (the same plans)"
    noise = claim_verdict(table([0.0, 0.0], route_sd=10.0, run_sd=5.0))
    assert noise["lo"] < 0 < noise["hi"] and noise["verdict"] == "inconclusive"
