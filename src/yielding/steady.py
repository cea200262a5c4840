"""Steady-state means with honest error bars, shared by every model.

A model's system yields a stream of samples (means of its observable over ``sample_steps``
steps each). This module

1. keeps the stream in bounded memory as equal-width block means (:class:`BlockSeries`:
   when full, neighbouring blocks merge pairwise, which preserves the mean and the
   autocorrelation structure at a coarser resolution);
2. removes the initial transient with MSER (White 1997): truncate the first ``d`` blocks,
   where ``d <= n/2`` minimises ``sum_{i>=d} (y_i - ybar_d)^2 / (n - d)^2``; a minimum at
   the edge of that range means the run is not stationary yet;
3. estimates the integrated autocorrelation time ``tau = 1 + 2 sum_{t=1}^{M} rho(t)``
   with Sokal's automatic window (the smallest ``M >= c tau(M)``, c = 5), and the standard
   error ``sqrt(var * tau / m)`` of the mean of the ``m`` kept blocks, with
   ``n_eff = m / tau`` effective samples;
4. runs the system in growing chunks until ``stderr <= rel_err * |mean|`` (or, if given,
   ``stderr <= abs_err``) with at least ``min_eff`` effective samples, a settled transient
   and a kept part (after the transient) at least the system's ``min_time``, its slowest
   physical scale (a model knows it, the series cannot: a run shorter than the time between
   slips states a small error for a mean that has not seen one), first met after n samples
   and met again after ``CONFIRM`` n (stopping at the first check that meets the target
   would favour the runs whose error happens to look small), or until ``t_max`` (recorded in
   ``stop_reason``). A system that reports itself ``arrested`` (a finite athermal system
   that stopped flowing) ends the run with mean 0 and error 0: a result, not a failure.
"""

import logging
import time
from dataclasses import asdict, dataclass

import numpy as np

log = logging.getLogger(__name__)

SOKAL_C = 5.0
CONFIRM = 1.5  # a target first met after n samples must hold again after CONFIRM n


@dataclass(frozen=True)
class Accuracy:
    """When a run stops (the keys of the config's ``accuracy``; its defaults are the schema's:
    :func:`yielding.config.accuracy`)."""

    rel_err: float
    t_max: float
    min_eff: int
    abs_err: float


@dataclass(frozen=True)
class Estimate:
    """Mean of a block series after transient removal, in units of blocks."""

    mean: float
    stderr: float
    n_eff: float
    tau: float  # integrated autocorrelation time, in blocks
    truncated: int  # blocks discarded as transient
    n: int  # blocks in the series
    settled: bool  # MSER found the transient's end inside the first half

    @property
    def rel_err(self) -> float:
        return self.stderr / abs(self.mean) if self.mean != 0.0 else (0.0 if self.stderr == 0.0 else np.inf)


@dataclass(frozen=True)
class SteadyState:
    """A steady-state mean and how it was obtained (times in model time units)."""

    mean: float
    stderr: float
    rel_err: float
    n_eff: float
    tau_int: float
    t_transient: float
    t_sim: float
    steps: int
    stop_reason: str  # "rel_err" or "abs_err" (that target met), "t_max" (time cap) or "arrested"
    settled: bool
    n_blocks: int
    block_time: float

    def as_dict(self) -> dict:
        return asdict(self)


class BlockSeries:
    """Equal-width block means of a sample stream, at most ``capacity`` of them."""

    def __init__(self, capacity: int = 1 << 14):
        if capacity < 4 or capacity % 2:
            raise ValueError(f"capacity must be even and >= 4, got {capacity}")
        self._values = np.empty(capacity)
        self.n = 0
        self.width = 1  # samples per block
        self._pending = np.empty(0)  # samples of the block being filled

    @property
    def values(self) -> np.ndarray:
        return self._values[: self.n]

    def extend(self, samples: np.ndarray) -> None:
        samples = np.concatenate((self._pending, np.asarray(samples, dtype=float)))
        while True:
            full = len(samples) // self.width
            room = len(self._values) - self.n
            take = min(full, room)
            if take:
                blocks = samples[: take * self.width].reshape(take, self.width).mean(axis=1)
                self._values[self.n : self.n + take] = blocks
                self.n += take
                samples = samples[take * self.width :]
            if len(samples) < self.width:
                self._pending = samples
                return
            self._coarsen()

    def state(self) -> dict:
        return {"values": self.values.copy(), "width": self.width, "pending": self._pending.copy()}

    def restore(self, state: dict) -> None:
        values = np.asarray(state["values"], dtype=float)
        self._values[: len(values)] = values
        self.n, self.width = len(values), int(state["width"])
        self._pending = np.asarray(state["pending"], dtype=float)

    def _coarsen(self) -> None:
        """Merge neighbouring blocks pairwise; the width doubles."""
        half = self.n // 2
        self._values[:half] = 0.5 * (self._values[0 : 2 * half : 2] + self._values[1 : 2 * half : 2])
        self.n = half
        self.width *= 2


def mser_truncation(y: np.ndarray) -> tuple[int, bool]:
    """MSER: the ``d`` in [0, n//2] minimising ``sum_{i>=d} (y_i - ybar_d)^2 / (n - d)^2``,
    and whether the minimum lies inside the range (the transient has ended)."""
    n = len(y)
    z = y - y.mean()  # centred, so the running sums do not cancel catastrophically
    s1 = np.cumsum(z[::-1])[::-1]
    s2 = np.cumsum((z * z)[::-1])[::-1]
    m = np.arange(n, 0, -1, dtype=float)
    dmax = n // 2
    ss = np.maximum(s2[: dmax + 1] - s1[: dmax + 1] ** 2 / m[: dmax + 1], 0.0)
    crit = ss / m[: dmax + 1] ** 2
    d = int(np.argmin(crit))
    return d, d < dmax


def integrated_autocorrelation_time(y: np.ndarray, c: float = SOKAL_C) -> float:
    """``tau = 1 + 2 sum_{t=1}^{M} rho(t)`` with Sokal's window, the smallest ``M >= c tau(M)``,
    times ``1 + (2M + 1)/n``, the first-order correction for the bias that subtracting the
    sample mean puts in the autocovariances (Wolff 2004, Comput. Phys. Commun. 156, 143:
    without it the error is about ``(M + 1/2)/n`` too small, 10 % at 100 effective samples);
    at least 1 (anticorrelation is not credited)."""
    n = len(y)
    z = y - y.mean()
    var = float(z @ z) / n
    if n < 2 or var == 0.0:
        return 1.0
    size = 1 << int(np.ceil(np.log2(2 * n)))
    f = np.fft.rfft(z, size)
    acf = np.fft.irfft(f * np.conj(f), size)[:n] / (n * var)
    taus = 2.0 * np.cumsum(acf) - 1.0  # tau(M) = 1 + 2 sum_{t=1}^{M} rho(t)
    window = np.arange(n) >= c * taus
    M = int(np.argmax(window)) if window.any() else n - 1
    return max(float(taus[M]) * (1.0 + (2 * M + 1) / n), 1.0)


def estimate(y: np.ndarray) -> Estimate:
    """Transient removal, mean and autocorrelation-aware standard error of a block series."""
    y = np.asarray(y, dtype=float)
    d, settled = mser_truncation(y)
    kept = y[d:]
    m = len(kept)
    tau = integrated_autocorrelation_time(kept)
    var = float(np.var(kept))
    stderr = float(np.sqrt(var * tau / m))
    return Estimate(float(kept.mean()), stderr, m / tau, tau, d, len(y), settled)


def target_met(est: Estimate, acc: Accuracy, covered: bool = True) -> str | None:
    """``"rel_err"`` or ``"abs_err"`` (whichever target the estimate meets), else None; none
    before the kept part of the run is ``covered`` (at least the system's ``min_time``)."""
    if not (covered and est.settled and est.n_eff >= acc.min_eff):
        return None
    if est.rel_err <= acc.rel_err:
        return "rel_err"
    if est.stderr <= acc.abs_err:
        return "abs_err"
    return None


def eta(
    est: Estimate,
    acc: Accuracy,
    done: int,
    max_samples: int,
    pace: float,
    *,
    met_at: int = 0,
    kept_time: float = np.inf,
    min_time: float = 0.0,
    sample_time: float = 1.0,
) -> tuple[float, str]:
    """(wall seconds left, what the stop waits for): the samples the run needs for each condition
    of its stop, the largest of them, at most ``max_samples``, at ``pace`` wall seconds a sample.

    The conditions: the error (relative or absolute target, whichever comes first, if the error
    falls as 1/sqrt(samples)), ``min_eff`` effective samples, a kept part of at least
    ``min_time`` (``kept_time`` now, ``sample_time`` a sample), and the confirmation: a target
    first met after n samples (``met_at``; or when all the others are met, if not yet) must hold
    again after ``CONFIRM`` n. ``t_max``: the cap comes first."""
    if met_at:
        need, what = CONFIRM * met_at, "the confirmation of the target met"
    else:
        grow = [(est.rel_err / acc.rel_err) ** 2 if acc.rel_err > 0 else np.inf]
        if acc.abs_err > 0:
            grow.append((est.stderr / acc.abs_err) ** 2)
        wants = {
            "rel_err" if grow[0] <= min(grow) else "abs_err": done * min(grow),
            "min_eff": done * acc.min_eff / max(est.n_eff, 1e-9),
            "min_time": done + max(0.0, min_time - kept_time) / sample_time,
        }
        what = max(wants, key=wants.get)
        need = CONFIRM * max(wants[what], done)
        what = f"{what}, then the confirmation"
    if need >= max_samples:
        need, what = max_samples, "t_max"
    return pace * max(0.0, need - done), what


def run_to_steady_state(
    system,
    acc: Accuracy,
    *,
    checkpoint=None,
    first_chunk: int = 512,
    max_chunk: int = 1 << 18,
    report_every: float = 10.0,
) -> SteadyState:
    """Run ``system`` until its steady-state mean meets ``acc`` or simulated time reaches ``acc.t_max``.

    ``system`` is a :class:`yielding.models.contract.System`: ``advance(n)`` returns the means
    of up to ``n`` consecutive samples (fewer only if it sets ``arrested``). The samples of the
    first ``burn_in`` (the model's relaxation from its start, at most half of ``t_max``) are
    dropped before MSER looks for what transient is left: MSER cannot see a slow relaxation
    smaller than the noise. Chunks grow as a quarter of the run so far; a target first met
    after n samples must hold again after ``CONFIRM`` n. With a
    :class:`yielding.checkpoint.Checkpoint`, the run starts from it if it holds this point, and
    writes it between chunks when due; chunk sizes depend only on the samples done, so a
    resumed run ends exactly as an uninterrupted one.
    """
    series = BlockSeries()
    sample_time = system.sample_steps * system.dt
    max_samples = max(1, int(np.floor(acc.t_max / sample_time)))
    burned = min(int(np.ceil(system.burn_in / sample_time)), max_samples // 2)
    saved = checkpoint.load(system) if checkpoint is not None else None
    if saved is not None:
        series.restore(saved)
    done = int(saved["done"]) if saved is not None else 0
    met_at = int(saved["met_at"]) if saved is not None and "met_at" in saved else 0  # samples when first met
    start = last_report = time.monotonic()
    started = done  # samples before this process (a resumed run's): the pace counts only its own
    while True:
        chunk = int(min(max(first_chunk, done // 4), max_chunk, max_samples - done))
        samples = system.advance(chunk)
        series.extend(samples[max(0, min(chunk, burned - done)) :])
        done += chunk
        if system.arrested:
            log.info("t=%.4g steps=%d: the system stopped flowing -> stop (arrested)", system.time, system.steps)
            still = Estimate(0.0, 0.0, 0.0, 0.0, 0, series.n, True)
            return _result(system, still, "arrested", system.time, series.width * sample_time)
        if done >= max_samples or (done > burned and series.n >= 4):  # past the burn-in
            est = estimate(series.values)
            block_time = series.width * sample_time
            met = target_met(est, acc, (est.n - est.truncated) * block_time >= system.min_time)
            met_at = (met_at or done) if met else 0
            reason = (met if met and done >= CONFIRM * met_at else None) or ("t_max" if done >= max_samples else None)
            now = time.monotonic()
            if reason or now - last_report >= report_every:
                last_report = now
                kept = (est.n - est.truncated) * block_time
                pace = (now - start) / max(done - started, 1)
                seconds, what = eta(
                    est,
                    acc,
                    done,
                    max_samples,
                    pace,
                    met_at=met_at,
                    kept_time=kept,
                    min_time=system.min_time,
                    sample_time=sample_time,
                )
                left = f", about {seconds:.0f} s left (waiting for {what})"
                _progress(system, est, acc, f" -> stop ({reason})" if reason else left)
            if reason:
                return _result(system, est, reason, burned * sample_time + est.truncated * block_time, block_time)
        if checkpoint is not None and checkpoint.due():
            checkpoint.save(system, series.state() | {"done": done, "met_at": met_at})


def _progress(system, est: Estimate, acc: Accuracy, tail: str) -> None:
    log.info(
        "t=%.4g steps=%d mean=%.6g rel_err=%.3g (target %.3g) n_eff=%.1f (min %d) transient=%d/%d blocks%s",
        system.time,
        system.steps,
        est.mean,
        est.rel_err,
        acc.rel_err,
        est.n_eff,
        acc.min_eff,
        est.truncated,
        est.n,
        tail,
    )


def _result(system, est: Estimate, reason: str, t_transient: float, block_time: float) -> SteadyState:
    """The run's :class:`SteadyState` from its last estimate (times in model units)."""
    return SteadyState(
        mean=est.mean,
        stderr=est.stderr,
        rel_err=est.rel_err,
        n_eff=est.n_eff,
        tau_int=est.tau * block_time,
        t_transient=t_transient,
        t_sim=system.time,
        steps=system.steps,
        stop_reason=reason,
        settled=est.settled,
        n_blocks=est.n,
        block_time=block_time,
    )
