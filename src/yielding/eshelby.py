"""The Eshelby propagator on an L x L periodic lattice, and its application through pyFFTW.

Conventions (SPEC 1), written once here and checked by ``tests/test_eshelby.py``:

    G_q = -4 qx^2 qy^2 / (qx^2 + qy^2)^2     for q != 0,   G_0 = q0 (model-specific)

with ``q = 2 pi k / L`` on the FFT frequency grid (``numpy.fft.fftfreq``), arrays in the
``rfft2`` layout (L, L//2 + 1). ``form="lattice"`` replaces each ``q^2`` by ``2 - 2 cos q``
(an option, never a silent default). Then ``-1 <= G_q <= 0``, ``G`` is symmetric under
``qx <-> qy``, ``qx -> -qx`` and ``qy -> -qy``, and the elastic field of ``e`` is
``(G * e)_i = IFFT(G_q FFT(e)_q)_i``: the Hamiltonian model uses ``q0 = 0`` (the field has
zero mean), the elasto-plastic model ``q0 = -kappa``.
"""

import numpy as np
import pyfftw
from numba import njit

FORMS = ("continuum", "lattice")


def eshelby_kernel(L: int, form: str = "continuum", q0: float = 0.0) -> np.ndarray:
    """``G_q`` in the rfft2 layout, shape (L, L//2 + 1)."""
    if form not in FORMS:
        raise ValueError(f"kernel form {form!r} is unknown; forms: {FORMS}")
    qy = 2 * np.pi * np.fft.fftfreq(L)[:, None]
    qx = 2 * np.pi * np.fft.rfftfreq(L)[None, :]
    if form == "continuum":
        qx2, qy2 = qx**2, qy**2
    else:
        qx2, qy2 = 2 - 2 * np.cos(qx), 2 - 2 * np.cos(qy)
    q2 = qx2 + qy2
    with np.errstate(invalid="ignore", divide="ignore"):
        G = -4.0 * qx2 * qy2 / q2**2
    G[0, 0] = q0
    G[np.abs(G) < 1e-300] = 0.0  # no subnormals in the kernel (they slow every multiply)
    return G


def self_term(G: np.ndarray, L: int) -> float:
    """``G_ii = (1/N) sum_q G_q`` over the full grid (the rfft2 half counted with its mirror)."""
    full = np.fft.irfft2(G, s=(L, L))  # real-space propagator
    return float(full[0, 0])


def elastic_field_numpy(e: np.ndarray, G: np.ndarray) -> np.ndarray:
    """Reference ``IFFT(G_q FFT(e))`` with NumPy (tests and the plain-NumPy benchmark)."""
    return np.fft.irfft2(G * np.fft.rfft2(e), s=e.shape)


@njit(cache=True)
def _multiply(spectrum, kernel):
    """``spectrum *= kernel`` on the interleaved (re, im) reals of the spectrum."""
    for i in range(spectrum.size):
        spectrum[i] *= kernel[i]


class EshelbyFFT:
    """``field <- IFFT(G_q FFT(source))`` with pyFFTW plans made once, on aligned buffers.

    ``source`` and ``field`` are the plans' own real arrays (write into ``source``, read
    ``field``); the 1/N of the inverse transform is folded into the kernel, and nothing is
    allocated per call.
    """

    def __init__(self, G: np.ndarray, L: int, threads: int = 1, flags=("FFTW_MEASURE",)):
        self.L = L
        self.source = pyfftw.empty_aligned((L, L), dtype="float64")
        self.field = pyfftw.empty_aligned((L, L), dtype="float64")
        self._spectrum = pyfftw.empty_aligned((L, L // 2 + 1), dtype="complex128")
        self._forward = pyfftw.FFTW(self.source, self._spectrum, axes=(0, 1), flags=flags, threads=threads)
        self._inverse = pyfftw.FFTW(
            self._spectrum, self.field, axes=(0, 1), direction="FFTW_BACKWARD", flags=flags, threads=threads
        )
        self._reals = self._spectrum.view(np.float64).reshape(-1)
        self._kernel = np.repeat(G / (L * L), 2, axis=1).reshape(-1)  # one factor for re and im
        self.source[:] = 0.0
        self.field[:] = 0.0

    def apply(self) -> np.ndarray:
        """Compute the field of the current ``source``; returns ``field``."""
        self._forward.execute()
        _multiply(self._reals, self._kernel)
        self._inverse.execute()
        return self.field

    def fft_pair(self) -> None:
        """The bare forward and inverse transforms (the benchmark's floor)."""
        self._forward.execute()
        self._inverse.execute()
