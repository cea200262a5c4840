"""The steady-state module: bounded memory, transient removal, honest error bars, stopping."""

import numpy as np
import pytest

from yielding.config import accuracy
from yielding.steady import (
    BlockSeries,
    estimate,
    integrated_autocorrelation_time,
    mser_truncation,
    run_to_steady_state,
)


class AR1:
    """x_{k+1} = mu + phi (x_k - mu) + noise, started ``offset`` away from mu (a transient).

    Each sample is one step (dt = 1); tau_int = (1 + phi) / (1 - phi) exactly.
    """

    dt = 1.0
    sample_steps = 1
    min_time = 0.0
    burn_in = 0.0
    arrested = False

    def __init__(self, seed, mu=1.0, phi=0.9, noise=0.05, offset=2.0):
        self.rng = np.random.default_rng(seed)
        self.mu, self.phi, self.noise = mu, phi, noise
        self.x = mu + offset
        self.steps = 0

    @property
    def time(self):
        return float(self.steps)

    def advance(self, n):
        out = np.empty(n)
        e = self.rng.normal(0.0, self.noise, n)
        for i in range(n):
            self.x = self.mu + self.phi * (self.x - self.mu) + e[i]
            out[i] = self.x
        self.steps += n
        return out


def test_block_series_keeps_mean_in_bounded_memory():
    rng = np.random.default_rng(0)
    data = rng.random(3 * 4096)
    series = BlockSeries(capacity=64)
    for chunk in np.split(data, 48):
        series.extend(chunk)
    assert series.n <= 64
    assert series.width * series.n + len(series._pending) == len(data)
    assert series.values.mean() == pytest.approx(data[: series.width * series.n].mean(), rel=1e-12)


def test_block_series_rejects_odd_capacity():
    with pytest.raises(ValueError, match="capacity"):
        BlockSeries(capacity=7)


@pytest.mark.parametrize("phi", [0.0, 0.5, 0.9])
def test_integrated_autocorrelation_time_of_ar1(phi):
    rng = np.random.default_rng(1)
    x = np.empty(200_000)
    x[0] = 0.0
    e = rng.normal(size=len(x))
    for i in range(1, len(x)):
        x[i] = phi * x[i - 1] + e[i]
    assert integrated_autocorrelation_time(x) == pytest.approx((1 + phi) / (1 - phi), rel=0.1)


def test_mser_cuts_the_transient():
    rng = np.random.default_rng(2)
    t = np.arange(4000)
    y = 1.0 + 5.0 * np.exp(-t / 100.0) + 0.1 * rng.normal(size=len(t))
    d, settled = mser_truncation(y)
    assert settled
    assert 300 < d < 1200  # where 5 exp(-t/100) sinks below the noise
    assert estimate(y).mean == pytest.approx(1.0, abs=0.01)


def test_mser_reports_an_unsettled_ramp():
    d, settled = mser_truncation(np.linspace(0.0, 1.0, 1000))
    assert not settled


def test_error_bars_match_the_scatter_at_realistic_effective_samples():
    """Stopped by the target at 50 to 200 effective samples (where the scenes' points stop),
    z = (mean - mu) / stderr over 300 independent runs has std(z) within [0.85, 1.25] of 1.
    Honest errors give 1.0 up to the t-like spread of an estimated error at about 100
    effective samples (1.08 measured); std(z) has a standard error of 0.045 here, so the band
    lies 5 and 4 of them from 1.08 (false failures below 0.1 %), and errors off by a factor
    1.5 (std(z) 0.72 or 1.62) fail it. Without the bias correction of tau, or stopping at the
    first check that meets the target, std(z) is 1.19 and 1.11."""
    acc = accuracy(rel_err=0.02, t_max=1e6, min_eff=50)
    z, n_eff = [], []
    for seed in range(300):
        res = run_to_steady_state(AR1(seed), acc)
        assert res.stop_reason == "rel_err" and res.t_transient > 0
        z.append((res.mean - 1.0) / res.stderr)
        n_eff.append(res.n_eff)
    assert 50 <= np.median(n_eff) <= 200
    assert 0.85 <= np.std(z) <= 1.25


def test_a_run_covers_its_models_slowest_scale_and_drops_its_burn_in():
    """No target counts before the kept part of the run (after the burn-in and the transient)
    spans the system's ``min_time``, and the burn-in's samples never enter the mean: an AR(1)
    started far from its mean, with a burn-in longer than that relaxation, has no transient
    left for MSER to cut and a mean within its error of mu."""
    quick = run_to_steady_state(AR1(3), accuracy(rel_err=0.02, t_max=1e6, min_eff=50))
    slow = AR1(3)
    slow.min_time = 4 * quick.t_sim
    res = run_to_steady_state(slow, accuracy(rel_err=0.02, t_max=1e6, min_eff=50))
    assert res.t_sim - res.t_transient >= slow.min_time > 3 * quick.t_sim
    burnt = AR1(4, offset=50.0)
    burnt.burn_in = 200.0  # 50 (0.9)^200 ~ 4e-8: relaxed
    res = run_to_steady_state(burnt, accuracy(rel_err=0.02, t_max=1e6, min_eff=50))
    assert res.t_transient >= 200.0 and abs(res.mean - 1.0) < 4 * res.stderr


def test_the_time_left_counts_every_condition_of_the_stop(monkeypatch, caplog):
    """A run whose error target is met long before its kept part spans ``min_time`` (as an EPM
    at L = 512, T = 0, whose error falls fast): its progress line must not say 0 s left while it
    waits, and says what it waits for. The clock ticks one wall second a reading."""
    import itertools
    import re
    import types

    from yielding import steady

    quick = run_to_steady_state(AR1(3), accuracy(rel_err=0.02, t_max=1e7, min_eff=50))
    slow = AR1(3)
    slow.min_time = 20 * quick.t_sim
    clock = itertools.count(0.0, 1.0)
    monkeypatch.setattr(steady, "time", types.SimpleNamespace(monotonic=lambda: next(clock)))
    with caplog.at_level("INFO", logger="yielding.steady"):
        res = run_to_steady_state(slow, accuracy(rel_err=0.02, t_max=1e7, min_eff=50), report_every=0.0)
    assert res.stop_reason == "rel_err"
    waiting = [r.getMessage() for r in caplog.records if "s left" in r.getMessage()]
    early = [m for m in waiting if float(re.match(r"t=(\S+)", m).group(1)) < slow.min_time]
    late = [m for m in early if float(re.match(r"t=(\S+)", m).group(1)) > 2 * quick.t_sim]  # the error is met
    assert late, waiting
    for message in early:
        assert not re.search(r"about 0 s left", message), message
    for message in late:
        assert "(waiting for min_time, then the confirmation)" in message, message


def test_stops_at_the_time_cap():
    res = run_to_steady_state(AR1(0), accuracy(rel_err=1e-6, t_max=5000.0, min_eff=50))
    assert res.stop_reason == "t_max"
    assert res.t_sim == pytest.approx(5000.0)
    assert res.rel_err > 1e-6


def test_an_absolute_target_also_stops_the_run():
    res = run_to_steady_state(AR1(1), accuracy(rel_err=1e-9, abs_err=2e-3, t_max=1e6, min_eff=50))
    assert res.stop_reason == "abs_err"
    assert res.stderr <= 2e-3


class Stopping(AR1):
    """An AR(1) process that stops (sets ``arrested``) after 300 samples."""

    arrested = False

    def advance(self, n):
        out = super().advance(min(n, 300 - self.steps))
        self.arrested = self.steps >= 300
        return out


def test_an_arrested_system_is_a_result():
    res = run_to_steady_state(Stopping(0), accuracy(rel_err=1e-3, t_max=1e6))
    assert res.stop_reason == "arrested"
    assert (res.mean, res.stderr) == (0.0, 0.0)
    assert res.t_sim == 300
