"""The models of the pipeline, by the name a scene gives them.

Each model module meets :mod:`yielding.models.contract` (a test checks it): ``DRIVE`` (the
imposed variable), ``OBSERVABLE`` (the measured one), ``make_system(params, T, drive, seed,
state=None)`` (a :class:`~yielding.models.contract.System`), ``check_params(params)`` (the
physical limits a schema cannot state), and ``estimated_seconds(params, accuracy)`` (a bound
on a point's wall time, for schedulers).
"""

from . import epm, hamiltonian, pt

MODELS = {"pt": pt, "hamiltonian": hamiltonian, "epm": epm}
