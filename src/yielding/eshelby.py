"""The Eshelby propagator on an L x L periodic lattice, and its application through pyFFTW.

Conventions, written once here and checked by ``tests/test_eshelby.py``:

    G_q = -4 qx^2 qy^2 / (qx^2 + qy^2)^2     for q != 0,   G_0 = q0 (model-specific)

with ``q = 2 pi k / L`` on the FFT frequency grid (``numpy.fft.fftfreq``), arrays in the
``rfft2`` layout (L, L//2 + 1). ``form="lattice"`` replaces each ``q^2`` by ``2 - 2 cos q``
(an option, never a silent default). Then ``-1 <= G_q <= 0``, ``G`` is symmetric under
``qx <-> qy``, ``qx -> -qx`` and ``qy -> -qy``, and the elastic field of ``e`` is
``(G * e)_i = IFFT(G_q FFT(e)_q)_i``: the Hamiltonian model uses ``q0 = 0`` (the field has
zero mean), the elasto-plastic model ``q0 = -kappa``.

The transforms are FFTW plans made once on aligned buffers, from the FFTW library that pyFFTW
uses (:func:`fftw_library_path` says where it is found; it is loaded on first use): pyFFTW's
own plan objects (:meth:`EshelbyFFT.fft_pair`), and raw plans of the same problems (from the
same wisdom) that compiled code executes without returning to Python (:func:`convolve`,
called by :meth:`EshelbyFFT.apply` and by the models' Numba loops).

Threads: a plan made for ``n`` threads (:func:`set_threads`, FFTW's OpenMP build, which pyFFTW's
wheel bundles) splits each transform's independent rows and columns over ``n`` threads; each
is computed as in one thread's plan of the same algorithm, so a given plan gives the same
result bit for bit at its thread count. FFTW's wisdom is per thread count (the thread count is
part of each problem's hash), so wisdom is measured for one count (:func:`export_wisdom`) and
plans only that count (:func:`yielding.layout.wisdom` names its file). Its threads wait passively (asleep)
between transforms, unless ``OMP_WAIT_POLICY`` is set: spinning, they hold a core that the serial
passes, or another job on a busy host, need (``benchmarks/bench_threads.py``). One thread
enters no OpenMP region, so the policy leaves one-thread runs as they were.
"""

import ctypes
import ctypes.util
import functools
import glob
import os
import sys
import weakref

os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")  # read once, when pyFFTW loads OpenMP (libgomp)

import llvmlite.binding  # noqa: E402
import numpy as np  # noqa: E402
import pyfftw  # noqa: E402
from numba import types  # noqa: E402

from .sources import njit  # noqa: E402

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


def fftw_library_path(pyfftw_dir: str, prefix: str, name: str = "fftw3") -> str | None:
    """Where the double-precision FFTW that pyFFTW uses is (``name="fftw3_omp"``: its OpenMP
    threads), by this rule: the copy a pyFFTW wheel bundles,
    ``PYFFTW_DIR/../pyfftw.libs/libNAME-*.so*`` (the first by name); else
    ``PREFIX/lib/libNAME.so*`` (a conda environment's); else the system's,
    ``ctypes.util.find_library(NAME)``; None if none is found."""
    patterns = (
        os.path.join(pyfftw_dir, os.pardir, "pyfftw.libs", f"lib{name}-*.so*"),
        os.path.join(prefix, "lib", f"lib{name}.so*"),
    )
    found = [path for pattern in patterns for path in sorted(glob.glob(pattern))]
    return os.path.normpath(found[0]) if found else ctypes.util.find_library(name)


@functools.cache
def _fftw() -> ctypes.CDLL:
    """pyFFTW's FFTW (:func:`fftw_library_path`), loaded on first use, its symbols made visible
    to Numba's linker (:func:`convolve` calls ``fftw_execute``)."""
    path = fftw_library_path(os.path.dirname(pyfftw.__file__), sys.prefix)
    if path is None:
        raise ImportError("eshelby: the FFTW library (libfftw3) that pyFFTW uses is not found")
    llvmlite.binding.load_library_permanently(path)
    lib = ctypes.CDLL(path)
    for name in ("fftw_plan_dft_r2c_2d", "fftw_plan_dft_c2r_2d"):
        getattr(lib, name).restype = ctypes.c_void_p
        getattr(lib, name).argtypes = [ctypes.c_int, ctypes.c_int, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_uint]
    lib.fftw_destroy_plan.argtypes = [ctypes.c_void_p]
    return lib


@functools.cache
def _fftw_threads() -> ctypes.CDLL:
    """FFTW's OpenMP threads (the library beside :func:`_fftw`), initialised on first use."""
    _fftw()
    path = fftw_library_path(os.path.dirname(pyfftw.__file__), sys.prefix, "fftw3_omp")
    if path is None:
        raise ImportError("eshelby: FFTW's threads (libfftw3_omp) are not found: only threads = 1 is possible")
    lib = ctypes.CDLL(path)
    lib.fftw_plan_with_nthreads.argtypes = [ctypes.c_int]
    if not lib.fftw_init_threads():
        raise ImportError(f"eshelby: fftw_init_threads failed ({path})")
    return lib


_FFTW_MEASURE = 0
_FFTW_WISDOM_ONLY = 1 << 21
_WISDOM = {"name": ""}  # the wisdom imported, if any: every later plan must then come from it
_THREADS = {"n": 1}  # FFTW threads of every plan made from now on (set_threads)


def set_threads(n: int) -> None:
    """Make every later plan a plan for ``n`` FFTW threads (1: the serial plans)."""
    if not (isinstance(n, int) and n >= 1):
        raise ValueError(f"threads = {n!r}: must be an integer >= 1")
    if n > 1:
        _fftw_threads()
    _THREADS["n"] = n


def export_wisdom(sizes, threads: int = 1) -> bytes:
    """The FFTW wisdom of the plans of every L in ``sizes`` at ``threads`` threads, measured
    now (FFTW_MEASURE)."""
    for L in sizes:
        EshelbyFFT(np.zeros((L, L // 2 + 1)), L, threads=threads)
    return pyfftw.export_wisdom()[0]


def import_wisdom(data: bytes, name: str) -> None:
    """Import the wisdom ``data`` (from :func:`export_wisdom`; ``name`` says where from). Every
    later plan must come from it (FFTW_WISDOM_ONLY), so that a measured plan, and with it every
    rounding of the transforms, is the same in every process that imports it."""
    if not pyfftw.import_wisdom((data, b"", b""))[0]:
        raise ValueError(f"fftw_wisdom: {name} is not FFTW wisdom (double precision) of this FFTW")
    _WISDOM["name"] = name


_execute = types.ExternalFunction("fftw_execute", types.void(types.intp))  # a plan, passed as its address


@njit(cache=True)
def convolve(plans, spectrum, kernel):
    """``field <- IFFT(G_q FFT(source))`` by the raw plans ``(forward, inverse)`` of an
    :class:`EshelbyFFT` (its ``plans``, ``spectrum_reals`` and ``kernel_reals``), from compiled code."""
    _execute(plans[0])
    for i in range(spectrum.size):  # spectrum *= kernel on the interleaved (re, im) reals
        spectrum[i] *= kernel[i]
    _execute(plans[1])


def _destroy_plans(*plans) -> None:
    for plan in plans:
        _fftw().fftw_destroy_plan(plan)


class EshelbyFFT:
    """``field <- IFFT(G_q FFT(source))`` with FFTW plans made once (FFTW_MEASURE, or from
    imported wisdom only: :func:`import_wisdom`), for ``threads`` threads (default: the
    process's, :func:`set_threads`), on aligned buffers.

    ``source`` and ``field`` are the plans' own real arrays (write into ``source``, read
    ``field``); the 1/N of the inverse transform is folded into the kernel, and nothing is
    allocated per call. ``real`` is the real-space propagator, ``G_ij = real[(i - j) mod L]``
    (both axes), for updates by a few sources.
    """

    def __init__(self, G: np.ndarray, L: int, threads: int | None = None):
        self.L = L
        self.threads = threads = _THREADS["n"] if threads is None else threads
        self.source = pyfftw.empty_aligned((L, L), dtype="float64")
        self.field = pyfftw.empty_aligned((L, L), dtype="float64")
        self._spectrum = pyfftw.empty_aligned((L, L // 2 + 1), dtype="complex128")
        flags, raw = ("FFTW_MEASURE",), _FFTW_MEASURE
        if _WISDOM["name"]:
            flags, raw = (*flags, "FFTW_WISDOM_ONLY"), raw | _FFTW_WISDOM_ONLY
        missing = f"fftw_wisdom: {_WISDOM['name']} has no plan for L = {L} at {threads} thread(s)"
        missing += f" (`yielding fftw-wisdom {L} --threads {threads} --out FILE`)"
        try:
            self._forward = pyfftw.FFTW(self.source, self._spectrum, axes=(0, 1), flags=flags, threads=threads)
            self._inverse = pyfftw.FFTW(
                self._spectrum, self.field, axes=(0, 1), direction="FFTW_BACKWARD", flags=flags, threads=threads
            )
        except RuntimeError as e:
            raise ValueError(missing) from e
        fftw = _fftw()
        if threads > 1:
            _fftw_threads().fftw_plan_with_nthreads(threads)
        forward = fftw.fftw_plan_dft_r2c_2d(L, L, self.source.ctypes.data, self._spectrum.ctypes.data, raw)
        inverse = fftw.fftw_plan_dft_c2r_2d(L, L, self._spectrum.ctypes.data, self.field.ctypes.data, raw)
        if threads > 1:
            _fftw_threads().fftw_plan_with_nthreads(1)
        if not (forward and inverse):
            _destroy_plans(*(plan for plan in (forward, inverse) if plan))
            raise ValueError(missing)
        self.plans = np.array([forward, inverse], dtype=np.intp)
        self._finalizer = weakref.finalize(self, _destroy_plans, forward, inverse)
        self.spectrum_reals = self._spectrum.view(np.float64).reshape(-1)
        self.kernel_reals = np.repeat(G / (L * L), 2, axis=1).reshape(-1)  # one factor for re and im
        self.real = np.fft.irfft2(G, s=(L, L))
        self.source[:] = 0.0
        self.field[:] = 0.0

    def apply(self) -> np.ndarray:
        """Compute the field of the current ``source``; returns ``field``."""
        convolve(self.plans, self.spectrum_reals, self.kernel_reals)
        return self.field

    def fft_pair(self) -> None:
        """The bare forward and inverse transforms (the benchmark's floor)."""
        self._forward.execute()
        self._inverse.execute()
