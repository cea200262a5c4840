"""The models of the pipeline, by the name a scene gives them.

Each model module meets :mod:`yielding.models.contract` (a test checks it): ``DRIVE`` (the
imposed variable), ``OBSERVABLE`` (the measured one), ``make_system(params, T, drive, seed,
state=None)`` (a :class:`~yielding.models.contract.System`), ``check_params(params)`` (the
physical limits a schema cannot state), and ``estimated_seconds(params, accuracy)`` (a bound
on a point's wall time, for schedulers).
"""

import importlib
from collections.abc import Mapping


class _Models(Mapping):
    """Model name -> module, each imported when first asked for: a PT job never loads the
    FFT libraries the lattice models need."""

    NAMES = ("pt", "hamiltonian", "epm")

    def __getitem__(self, name: str):
        if name not in self.NAMES:
            raise KeyError(name)
        return importlib.import_module(f"{__name__}.{name}")

    def __iter__(self):
        return iter(self.NAMES)

    def __len__(self) -> int:
        return len(self.NAMES)


MODELS = _Models()
