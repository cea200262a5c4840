"""Threads (a scene's ``threads``: FFTW's, and Numba's for the Hamiltonian pass): each thread count
reproducible bit for bit, counts agreeing within errors, the threaded pass updating each site as
the serial one, and wisdom that plans its own thread count only."""

import hashlib
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from yielding import eshelby, layout
from yielding.config import accuracy, model_defaults
from yielding.models import MODELS
from yielding.models.hamiltonian import POTENTIALS, _stepper
from yielding.simulate import simulate_point

POINTS = {  # (model, params, T, drive): a lattice point of each model whose relaxation takes FFT pairs
    "hamiltonian": ("hamiltonian", {"L": 64}, 0.01, 0.5),
    "epm_finite": ("epm", {"L": 64, "events": "finite", "dt": 0.1}, 0.01, 0.1),
}
Z = 3.29  # two-sided normal quantile of 1e-3: the false-failure rate of each comparison within errors


@pytest.fixture
def threads():
    """Set the process's FFTW threads for a test; back to 1 after it."""
    if eshelby._WISDOM["name"]:
        pytest.skip("this process imported wisdom: its plans are fixed")
    yield eshelby.set_threads
    eshelby.set_threads(1)


def _state_digest(system) -> str:
    sha = hashlib.sha256()
    for key, value in sorted(system.get_state().items()):
        sha.update(key.encode() + np.asarray(value).tobytes())
    return sha.hexdigest()


@pytest.mark.parametrize("name", sorted(POINTS))
def test_two_runs_at_two_threads_are_the_same_bit_for_bit(threads, name):
    """Two systems with plans for 2 threads (the second from the wisdom the first measured) run
    the same chain: same samples, same final state, to the bit."""
    model, params, T, drive = POINTS[name]
    threads(2)
    runs = []
    for _ in range(2):
        system = MODELS[model].make_system({**model_defaults(model), **params}, T, drive, seed=7)
        assert system.fft.threads == 2
        if model == "hamiltonian":  # and its per-site pass runs over Numba's threads
            assert system._step is _stepper(POTENTIALS.index(system.params["potential"]), True)
        runs.append((system.advance(40), _state_digest(system)))
    assert np.array_equal(runs[0][0], runs[1][0]) and runs[0][1] == runs[1][1]


@pytest.mark.parametrize("name", sorted(POINTS))
def test_one_and_two_threads_agree_within_errors(threads, name):
    """The steady-state mean at 2 threads and at 1 thread (same seed; their chains part by
    rounding) differ by less than Z combined standard errors: a false failure once in 1000
    per model if the two were independent, less as they are correlated."""
    model, params, T, drive = POINTS[name]
    params = {**model_defaults(model), **params}
    acc = accuracy(rel_err=0.005, t_max=3000.0, min_eff=30)
    rows = {}
    for n in (1, 2):
        threads(n)
        rows[n], _ = simulate_point(model, params, T, drive, 11, acc)
    obs = MODELS[model].OBSERVABLE
    diff = rows[2][obs] - rows[1][obs]
    err = np.hypot(rows[1][f"{obs}_err"], rows[2][f"{obs}_err"])
    assert abs(diff) < Z * err, f"{name}: {rows[2][obs]} at 2 threads against {rows[1][obs]} at 1 (error {err:.2g})"


@pytest.mark.parametrize("potential", ["cuspy", "smooth"])
@pytest.mark.parametrize("T", [0.0, 0.01])
@pytest.mark.parametrize("L", [8, 36])
def test_the_threaded_pass_updates_each_site_as_the_serial_one(L, T, potential):
    """One Hamiltonian pass, threaded and serial, from the same state and field: every site's
    strain and interval agree to the bit (the same arithmetic per site), the sums agree within
    rounding (N ulps of their terms' scale), and the threaded pass gives the same bits on one
    Numba thread as on two (its sums go block by block, in block order). L = 36 ends in a
    partial block of sites, L = 8 is one block."""
    import numba

    system = MODELS["hamiltonian"].make_system({**model_defaults("hamiltonian"), "L": L}, 0.0, 0.5, seed=5)
    rng = np.random.default_rng(L)
    field = rng.normal(0.0, 2.0, L * L)  # strong enough that many sites leave their interval
    noise = rng.normal(0.0, 0.1, L * L) if T > 0 else None
    start = {name: getattr(system, name).copy() for name in ("e", "el", "er", "k")}

    def one_pass(threaded, numba_threads=1):
        arrays = {name: value.copy() for name, value in start.items()}
        numba.set_num_threads(numba_threads)
        sums = _stepper(POTENTIALS.index(potential), threaded)(
            arrays["e"], field, arrays["el"], arrays["er"], arrays["k"], np.uint64(system.key), 0.5, 0.5, 1.0, noise
        )
        return arrays, sums

    serial, sums = one_pass(False)
    assert (serial["k"] != start["k"]).sum() > L  # the bookkeeping ran
    for n in (1, min(2, numba.config.NUMBA_NUM_THREADS)):
        threaded, tsums = one_pass(True, n)
        assert all(np.array_equal(serial[name], threaded[name]) for name in serial)
        assert tsums == pytest.approx(sums, rel=0, abs=L * L * 1e-15 * (1 + abs(sums[0]) + abs(sums[1])))
        assert tsums == one_pass(True, 1)[1]


def test_wisdom_plans_its_own_thread_count_only(tmp_path):
    """Wisdom measured at one thread count plans that count only: a process that imported
    1-thread wisdom refuses a 2-thread plan (naming L, the count and the command), and the
    other way round; the file names carry the count (yielding.layout.wisdom)."""
    files = {}
    for n in (1, 2):
        files[n] = Path(layout.wisdom(tmp_path, 16, n))
        cmd = [sys.executable, "-m", "yielding", "fftw-wisdom", "16", "--threads", str(n), "--out", str(files[n])]
        subprocess.run(cmd, check=True, capture_output=True)
    assert files[1].read_bytes() != files[2].read_bytes()
    for have, want in ((1, 2), (2, 1)):
        code = (
            "import sys; from yielding import eshelby as e\n"
            f"e.import_wisdom(open({str(files[have])!r}, 'rb').read(), 'W')\n"
            f"e.set_threads({have}); e.EshelbyFFT(e.eshelby_kernel(16), 16)\n"
            f"e.set_threads({want})\n"
            "try:\n    e.EshelbyFFT(e.eshelby_kernel(16), 16)\nexcept ValueError as x:\n    sys.exit(str(x))\n"
        )
        proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
        assert proc.returncode == 1, proc.stderr
        assert f"no plan for L = 16 at {want} thread(s)" in proc.stderr and f"--threads {want}" in proc.stderr


def test_a_thread_count_below_one_is_refused():
    for bad in (0, -1, 1.5):
        with pytest.raises(ValueError, match="threads"):
            eshelby.set_threads(bad)
    assert eshelby._THREADS["n"] == 1


def test_the_estimate_uses_the_committed_thread_benchmark():
    """The parallel fractions the estimate uses are those of the committed benchmark table
    (reference/bench_threads.parquet), as :func:`yielding.cost.thread_fractions` reads them."""
    import pandas as pd

    from yielding import cost

    table = pd.read_parquet(Path(__file__).parents[1] / "reference" / "bench_threads.parquet")
    assert cost.thread_fractions(table) == cost.THREAD_FRACTION


def test_the_estimate_follows_the_threads(monkeypatch):
    """A scene's `threads` n: its points' wall time is the recorded one over S(L, n) (Amdahl's law
    through the benchmark's parallel fraction), its jobs hold n cores each, and one thread, or a
    model without FFTs, is unchanged."""
    from yielding import cost

    monkeypatch.setitem(cost.THREAD_FRACTION, "epm", {256: 0.5, 1024: 0.5})
    assert cost.thread_speedup("epm", 512, 1) == 1 and cost.thread_speedup("pt", 512, 4) == 1
    assert cost.thread_speedup("epm", 512, 2) == pytest.approx(1 / (0.5 + 0.25))
    records = cost.as_records(
        __import__("pandas").DataFrame(
            {
                "scene": ["s"],
                "model": ["epm"],
                "T": [0.0],
                "gdot": [0.01],
                "sigma": [0.8],
                "observable": ["sigma"],
                "wall_s": [60.0],
                "steps": [1],
                "t_sim": [10.0],
                "stop_reason": ["t_max"],
                "target_rel_err": [0.01],
                "host": ["h"],
                "dt": [0.1],
                "L": [512],
            }
        )
    )
    spec = {"model": "epm", "params": {"L": 512, "dt": 0.1}, "accuracy": {"rel_err": 0.01}}
    one = cost.scaled_records(records, spec | {"threads": 1})["wall_s"].iloc[0]
    two = cost.scaled_records(records, spec | {"threads": 2})["wall_s"].iloc[0]
    assert one == pytest.approx(60.0) and two == pytest.approx(60.0 * 0.75)
    assert cost.makespan([10.0, 10.0], 2, threads=[2, 2]) == 20.0  # two 2-thread jobs on 2 cores: one after the other
    assert cost.makespan([10.0, 10.0], 2) == 10.0
