"""One simulation point, from parameters to a result record with its provenance."""

import logging
import time

from .errors import BadState
from .io import provenance
from .keys import fmt
from .models import MODELS
from .steady import Accuracy, run_to_steady_state

log = logging.getLogger(__name__)


def simulate_point(
    model: str, params: dict, T: float, drive: float, seed: int, accuracy: Accuracy, state=None, checkpoint=None
) -> tuple[dict, dict]:
    """Run one (T, driving value) point of ``model`` to its steady state, from ``state`` if
    given (and from ``checkpoint``, a :class:`yielding.checkpoint.Checkpoint`, if it holds this
    point); returns its result row and its final physical state.

    The point's random stream is ``noise.stream(seed, T, drive)``, so the same
    arguments give the same result bit for bit, from the workflow or from the command line.
    """
    mod = MODELS[model]
    keys = (fmt(T), fmt(drive))
    try:
        system = mod.make_system(params, T, drive, seed, state)
    except (KeyError, ValueError, TypeError, IndexError) as err:
        if state is None:
            raise
        why = f"no {err}" if isinstance(err, KeyError) else " ".join(str(err).split())
        raise BadState(f"not a state of this {model} point ({why})") from None
    log.info("%s: T=%s %s=%s params=%s accuracy=%s", model, keys[0], mod.DRIVE, keys[1], params, accuracy)
    wall, cpu = time.perf_counter(), time.process_time()
    result = run_to_steady_state(system, accuracy, checkpoint=checkpoint)
    wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
    obs = mod.OBSERVABLE
    row = {
        "model": model,
        "T": float(T),
        mod.DRIVE: float(drive),
        obs: result.mean,
        f"{obs}_err": result.stderr,
        "observable": obs,
        **{k: v for k, v in result.as_dict().items() if k not in ("mean", "stderr")},
        "target_rel_err": accuracy.rel_err,
        "t_max": accuracy.t_max,
        "min_eff": accuracy.min_eff,
        "target_abs_err": accuracy.abs_err,
        "seed": seed,
        "rng_keys": "/".join(keys),
        "wall_s": wall,
        "cpu_s": cpu,
        **params,
        **provenance(),
    }
    log.info(
        "done: %s = %.6g +- %.2g (%s after t=%.4g, %d steps, %.1f s)",
        obs,
        result.mean,
        result.stderr,
        result.stop_reason,
        result.t_sim,
        result.steps,
        wall,
    )
    return row, system.get_state()
