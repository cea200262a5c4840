"""The models of the pipeline, by the name a scene gives them.

Each model module has ``DRIVE`` (the imposed variable), ``OBSERVABLE`` (the measured one),
``make_system(params, T, drive, seed, state=None)`` (a system for the steady-state module:
``dt``, ``sample_steps``, ``steps``, ``time``, ``advance(n)``, ``get_state()``),
``check_params(params)`` (the physical limits a schema cannot state), and
``estimated_seconds(params, accuracy)`` (a bound on a point's wall time, for schedulers).
"""

from . import epm, hamiltonian, pt

MODELS = {"pt": pt, "hamiltonian": hamiltonian, "epm": epm}
