"""Random streams and noise samplers shared by the models.

Every point of a scene draws from its own PCG64 stream, derived from the scene's seed and
the point's formatted temperature and driving value, so adding a point to a scene changes
no other point. Kernels take the ``numpy.random.Generator`` itself: Numba draws NumPy's
exact stream in compiled code and advances the generator's state in place, so
``rng.bit_generator.state`` is a complete checkpoint of the noise.
"""

import math
import zlib

import numpy as np

from .keys import fmt


def point_rng(seed: int, *keys: str) -> np.random.Generator:
    """The generator of one point: PCG64 seeded by SeedSequence(seed, spawn_key=crc32(keys))."""
    spawn_key = tuple(zlib.crc32(key.encode()) for key in keys)
    return np.random.Generator(np.random.PCG64(np.random.SeedSequence(seed, spawn_key=spawn_key)))


def stream(seed: int, T: float, drive: float) -> np.random.Generator:
    """The stream of the point (T, drive) of a scene seeded ``seed``: :func:`point_rng` keyed by
    the formatted values (:func:`yielding.keys.fmt`), as every model's ``make_system`` takes it."""
    return point_rng(seed, fmt(T), fmt(drive))


def fill_eta_h(rng: np.random.Generator, out: np.ndarray, H: float, eps: float, work: np.ndarray) -> None:
    """Fill ``out`` with draws of ``eta_H = S (1/(R^H + eps) - 1)`` (``work``: scratch, same size).

    One uniform ``v`` per draw: ``r = 2 v - 1``, ``S = +1`` if ``r >= 0`` else ``-1``, and
    ``R = |r|`` is uniform on [0, 1] and independent of ``S``. Vectorised NumPy (SIMD
    ``power``), which costs a third of a scalar ``pow`` per step inside a serial loop.
    """
    rng.random(out=out)
    np.multiply(out, 2.0, out=out)
    np.subtract(out, 1.0, out=out)
    np.abs(out, out=work)
    np.power(work, H, out=work)
    np.add(work, eps, out=work)
    np.reciprocal(work, out=work)
    np.subtract(work, 1.0, out=work)
    np.copysign(1.0, out, out=out)
    np.multiply(out, work, out=out)


def sample_eta_h(rng: np.random.Generator, n: int, H: float, eps: float) -> np.ndarray:
    """``n`` draws of ``eta_H`` by the models' own sampler."""
    out = np.empty(n)
    fill_eta_h(rng, out, H, eps, np.empty(n))
    return out


def stable_scale(H: float) -> float:
    """The scale ``c`` of the symmetric stable law of index ``alpha = 1/H`` whose tail is
    eta_H's, ``P(|X| > y) ~ y^(-alpha)``: ``c = C_alpha^(-1/alpha)`` with
    ``C_alpha = 2 Gamma(alpha) sin(pi alpha / 2) / pi`` (Samorodnitsky-Taqqu, Property 1.2.15)."""
    alpha = 1.0 / H
    return (2.0 * math.gamma(alpha) * math.sin(math.pi * alpha / 2) / math.pi) ** (-H)


def fill_stable(rng: np.random.Generator, out: np.ndarray, H: float, work: np.ndarray) -> None:
    """Fill ``out`` with symmetric stable draws of index ``alpha = 1/H`` (1/2 < H < 1) and
    eta_H's tail (:func:`stable_scale`); ``work``: scratch of shape ``(2, >= out.size)``.

    Chambers-Mallows-Stuck, with V uniform on [-pi/2, pi/2) and W exponential of mean 1:

        X = c sin(alpha V) / cos(V)^(1/alpha) [cos((1 - alpha) V) / W]^((1 - alpha)/alpha)

    A sum of n draws is n^H times a draw of the same law, so the driver's jumps over a strain
    interval have one law whatever the step: the dt -> 0 limit of n^(-H) times a sum of n eta_H.
    """
    alpha = 1.0 / H
    w, c = work[0, : out.size], work[1, : out.size]
    rng.random(out=out)
    np.subtract(out, 0.5, out=out)
    np.multiply(out, math.pi, out=out)  # V; cos(V) >= cos(-pi/2) = 6e-17 > 0 in float64
    rng.standard_exponential(out=w)  # W; W = 0 gives X = 0, with no division by it
    np.multiply(out, 1.0 - alpha, out=c)
    np.cos(c, out=c)  # > 0 for alpha < 2
    np.divide(w, c, out=c)
    np.power(c, alpha - 1.0, out=c)  # [W / cos((1 - alpha) V)]^(alpha - 1)
    np.cos(out, out=w)
    np.divide(c, w, out=c)
    np.power(c, H, out=c)
    np.multiply(out, alpha, out=out)
    np.sin(out, out=out)
    np.multiply(out, c, out=out)
    np.multiply(out, stable_scale(H), out=out)


def sample_stable(rng: np.random.Generator, n: int, H: float) -> np.ndarray:
    """``n`` draws of :func:`fill_stable`'s law."""
    out = np.empty(n)
    fill_stable(rng, out, H, np.empty((2, n)))
    return out


def eta_h_survival(y, H: float, eps: float):
    """Exact ``P(|eta_H| > y) = (1/(1 + y) - eps)^(1/H)`` of :func:`eta_h`, for ``y > eps``."""
    y = np.asarray(y, dtype=float)
    return np.clip(1.0 / (1.0 + y) - eps, 0.0, 1.0) ** (1.0 / H)
