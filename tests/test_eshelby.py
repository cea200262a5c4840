"""The Eshelby propagator's conventions (written in yielding.eshelby) and its pyFFTW application."""

import subprocess
import sys

import numpy as np
import pytest

from yielding import eshelby
from yielding.eshelby import EshelbyFFT, elastic_field_numpy, eshelby_kernel, self_term


def full_grid(L, form="continuum"):
    """G_q on the full (L, L) frequency grid, from the same formula."""
    qy = 2 * np.pi * np.fft.fftfreq(L)[:, None]
    qx = 2 * np.pi * np.fft.fftfreq(L)[None, :]
    if form == "lattice":
        qx2, qy2 = 2 - 2 * np.cos(qx), 2 - 2 * np.cos(qy)
    else:
        qx2, qy2 = qx**2, qy**2
    with np.errstate(invalid="ignore", divide="ignore"):
        G = -4 * qx2 * qy2 / (qx2 + qy2) ** 2
    G[0, 0] = 0.0
    return G


@pytest.mark.parametrize("L", [2, 3, 8, 15, 64])
@pytest.mark.parametrize("form", ["continuum", "lattice"])
def test_kernel_conventions(L, form):
    G = eshelby_kernel(L, form, q0=0.0)
    assert G.shape == (L, L // 2 + 1)
    assert G[0, 0] == 0.0
    assert np.all((G >= -1.0) & (G <= 0.0))
    full = full_grid(L, form)
    np.testing.assert_allclose(G, full[:, : L // 2 + 1], atol=1e-15)
    np.testing.assert_allclose(full, full.T, atol=1e-15)  # qx <-> qy
    np.testing.assert_allclose(full, np.roll(full[::-1, :], 1, axis=0), atol=1e-15)  # qy -> -qy
    np.testing.assert_allclose(full, np.roll(full[:, ::-1], 1, axis=1), atol=1e-15)  # qx -> -qx


def test_q0_is_the_models_choice():
    assert eshelby_kernel(16, q0=-1.0)[0, 0] == -1.0
    with pytest.raises(ValueError, match="form"):
        eshelby_kernel(16, "hexagonal")


def test_self_term_of_the_continuum_kernel():
    """G_ii = (1/N) sum_q G_q: about -0.57 for the continuum form with G_0 = -1."""
    g = self_term(eshelby_kernel(256, q0=-1.0), 256)
    assert g == pytest.approx(-0.57, abs=0.01)
    np.testing.assert_allclose(g, full_grid(256).sum() / 256**2 - 1 / 256**2, rtol=1e-12)


@pytest.mark.parametrize("L", [8, 15, 32])
def test_elastic_field_of_uniform_and_random_fields(L):
    fft = EshelbyFFT(eshelby_kernel(L), L)
    fft.source[:] = 3.7
    assert np.abs(fft.apply()).max() < 1e-14  # a uniform strain makes no field
    rng = np.random.default_rng(0)
    e = rng.normal(size=(L, L))
    fft.source[:] = e
    field = fft.apply()
    assert abs(field.mean()) < 1e-15  # G_0 = 0: the field has zero mean
    np.testing.assert_allclose(field, elastic_field_numpy(e, eshelby_kernel(L)), atol=1e-13)
    assert np.array_equal(fft.source, e), "the forward transform must not overwrite its input"


def test_wisdom_that_is_not_fftw_wisdom_is_refused():
    with pytest.raises(ValueError, match="not FFTW wisdom"):
        eshelby.import_wisdom(b"(not wisdom)", "junk.wisdom")
    assert eshelby._WISDOM["name"] == ""  # nothing imported: plans are still measured


def test_a_lattice_missing_from_the_wisdom_is_refused(tmp_path):
    """Once wisdom is imported, every plan must come from it: a lattice it has no plan for is
    an error that names L and the command that makes its wisdom (in a fresh process, since the
    import is for the whole process)."""
    wisdom = tmp_path / "L=8.wisdom"
    subprocess.run([sys.executable, "-m", "yielding", "fftw-wisdom", "8", "--out", str(wisdom)], check=True)
    code = (
        "import sys; from yielding import eshelby as e\n"
        f"e.import_wisdom(open({str(wisdom)!r}, 'rb').read(), 'W')\n"
        "e.EshelbyFFT(e.eshelby_kernel(8), 8)\n"
        "try:\n    e.EshelbyFFT(e.eshelby_kernel(12), 12)\nexcept ValueError as x:\n    sys.exit(str(x))\n"
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert proc.returncode == 1 and "W has no plan for L = 12" in proc.stderr and "fftw-wisdom 12" in proc.stderr


def test_the_fftw_library_rule(tmp_path):
    """pyFFTW's bundled copy (double precision, not libfftw3f), else the environment's lib."""
    wheel = tmp_path / "site" / "pyfftw"
    libs = tmp_path / "site" / "pyfftw.libs"
    env = tmp_path / "env"
    for folder in (wheel, libs, env / "lib"):
        folder.mkdir(parents=True)
    (env / "lib" / "libfftw3.so.3").touch()
    assert eshelby.fftw_library_path(str(wheel), str(env)) == str(env / "lib" / "libfftw3.so.3")
    (libs / "libfftw3f-1a2b.so.3.6.9").touch()
    (libs / "libfftw3-3c4d.so.3.6.9").touch()
    assert eshelby.fftw_library_path(str(wheel), str(env)) == str(libs / "libfftw3-3c4d.so.3.6.9")


def test_the_fftw_library_found_is_the_one_pyfftw_loaded():
    """The raw plans must share pyFFTW's FFTW (its wisdom, its plans): the library the rule finds
    is mapped into a process that has imported pyFFTW alone (the OS's own record, /proc/self/maps),
    and importing this module loads no library (it is found on first use)."""
    maps = "/proc/self/maps"
    if not __import__("os").path.exists(maps):
        pytest.skip("needs /proc (Linux)")
    code = (
        "import os, sys, pyfftw; before = open('/proc/self/maps').read()\n"
        "from yielding import eshelby as e\n"
        "path = os.path.realpath(e.fftw_library_path(os.path.dirname(pyfftw.__file__), sys.prefix))\n"
        "print(path in before, e._fftw.cache_info().currsize)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.split() == ["True", "0"]
