"""The fit tables' rows, one dataclass per fit: its fields are the table's columns, in order,
declared here once (the fits return plain dicts, which a record checks when it is written).

    T0Fit             fits/SCENE/T0.parquet              gdot = A (sigma - sigma_c)^beta at T = 0
    CollapseFit       fits/SCENE/collapse.parquet        the free (psi, 1/alpha, sigma_c) of the measure S
    MasterCurveFit    fits/SCENE/master_curve.parquet    y = [C^-1 ln(C'/x^kappa + 1)]^(1/alpha)
    JohnsonSamwerFit  fits/SCENE/johnson_samwer.parquet  the log and the regularised form, a row each
    FlowCollapseFit   fits/SCENE/FIG.parquet             S at a flow_collapse figure's exponents, beta_eff

A table on disk has a record's columns and the provenance columns after them
(:func:`yielding.io.provenance`). A field with a default is one an older table may lack.
"""

import dataclasses
from typing import ClassVar

NAN = float("nan")


@dataclasses.dataclass(frozen=True)
class Record:
    """A fit table's row: ``to_row()`` gives its columns, ``from_row(row)`` reads them back (a
    mapping or a pandas row; other columns, such as the provenance, are left out)."""

    FIT: ClassVar[tuple[str, ...]]  # the values of its ``fit`` column

    @classmethod
    def columns(cls) -> tuple[str, ...]:
        return tuple(f.name for f in dataclasses.fields(cls))

    @classmethod
    def from_row(cls, row):
        have = [f for f in dataclasses.fields(cls) if f.name in row or f.default is dataclasses.MISSING]
        return cls(**{f.name: row[f.name] for f in have})

    def to_row(self) -> dict:
        return {name: getattr(self, name) for name in self.columns()}


@dataclasses.dataclass(frozen=True)
class T0Fit(Record):
    """The T = 0 fit (:func:`yielding.analysis.fits.fit_t0`): ``*_err`` curvature errors,
    ``*_boot_err`` the bootstrap's; a flat curve has sigma_c only (beta NaN, A infinite) and
    ``flat_gdot_max``, the largest gdot where it stays flat."""

    FIT = ("T0",)
    fit: str
    shape: str
    sigma_c: float
    sigma_c_err: float
    sigma_c_boot_err: float
    beta: float
    beta_err: float
    beta_boot_err: float
    A: float
    A_err: float
    A_boot_err: float
    chi2: float
    dof: int
    chi2_dof: float
    p_value: float
    error_scale: float
    n_points: int
    n_candidates: int
    range_rule: str
    p_min: float
    n_boot: int
    gdot_min: float
    gdot_max: float
    sigma_min: float
    sigma_max: float
    measured: str
    flat_gdot_max: float = NAN
    scene: str = ""

    @property
    def flat(self) -> bool:
        return self.shape == "flat"

    def describe(self) -> str:
        beta = "flat" if self.flat else f"beta = {self.beta:.3g} +- {self.beta_boot_err:.2g}"
        return f"{self.scene} T = 0: sigma_c = {self.sigma_c:.4g} +- {self.sigma_c_boot_err:.2g}, {beta}"


@dataclasses.dataclass(frozen=True)
class CollapseFit(Record):
    """The free collapse fit (:func:`yielding.analysis.collapse_fit.fit_collapse`): the best
    (psi, 1/alpha, sigma_c) with bootstrap errors, S_min; ``theory_*`` the measure at the theory's
    exponents, ``*_window_sys`` the window's systematic errors (NaN where not asked for);
    ``selection`` the points' selection (JSON)."""

    FIT = ("collapse",)
    fit: str
    psi: float
    psi_err: float
    inv_alpha: float
    inv_alpha_err: float
    sigma_c: float
    sigma_c_err: float
    beta: float
    beta_err: float
    psi_inv_alpha_corr: float
    S_min: float
    error_scale: float
    at_bound: bool
    sigma_c_fixed: bool
    n_points: int
    n_overlap: int
    n_temperatures: int
    T_min: float
    T_max: float
    x_min: float
    x_max: float
    y_min: float
    y_max: float
    n_boot: int
    measured: str
    theory_psi: float = NAN
    theory_inv_alpha: float = NAN
    theory_sigma_c: float = NAN
    theory_S: float = NAN
    n_window_variants: int = 0
    psi_window_sys: float = NAN
    inv_alpha_window_sys: float = NAN
    psi_inv_alpha_window_corr: float = NAN
    selection: str = ""
    scene: str = ""

    def describe(self) -> str:
        psi = f"psi = {self.psi:.3g} +- {self.psi_err:.2g}"
        inv_alpha = f"1/alpha = {self.inv_alpha:.3g} +- {self.inv_alpha_err:.2g}"
        return f"{self.scene} free collapse: {psi}, {inv_alpha}, S_min = {self.S_min:.3g}"


@dataclasses.dataclass(frozen=True)
class MasterCurveFit(Record):
    """The master-curve fit (:func:`yielding.analysis.master_curve.fit_master_curve`) with the
    exponents and the T = 0 sigma_c it scaled with; errors Birge-scaled."""

    FIT = ("master_curve",)
    fit: str
    C: float
    C_err: float
    C_prime: float
    C_prime_err: float
    kappa: float
    kappa_err: float
    chi2: float
    dof: int
    p_value: float
    error_scale: float
    at_bound: bool
    n_points: int
    inv_alpha: float
    psi: float
    sigma_c: float
    scene: str = ""


@dataclasses.dataclass(frozen=True)
class JohnsonSamwerFit(Record):
    """One Johnson-Samwer form (:mod:`yielding.analysis.johnson_samwer`): ``js_log`` has C0, C, C'
    and beta, ``js_regularised`` C, C', kappa and at_bound (NaN: the other form's); both the
    exponents, the strain rates read (``gdot_levels``, comma-separated)."""

    FIT = ("js_log", "js_regularised")
    fit: str
    C0: float = NAN
    C0_err: float = NAN
    C: float = NAN
    C_err: float = NAN
    C_prime: float = NAN
    C_prime_err: float = NAN
    chi2: float = NAN
    dof: int = 0
    p_value: float = NAN
    error_scale: float = NAN
    n_points: int = 0
    sigma_c: float = NAN
    psi: float = NAN
    inv_alpha: float = NAN
    beta: float = NAN
    kappa: float = NAN
    kappa_err: float = NAN
    at_bound: bool | float = NAN
    gdot_levels: str = ""
    scene: str = ""


@dataclasses.dataclass(frozen=True)
class FlowCollapseFit(Record):
    """What a flow_collapse figure draws beside its data (:mod:`yielding.analysis.collapse_measure`),
    a row per collapse: ``collapse`` (the figure's exponents), ``extra`` (each of its
    extra_collapses, in order) with the measure S at (psi, 1/alpha, sigma_c), NaN where the curves
    do not overlap; ``effective_beta``: beta_eff of the T = 0 points over [dsigma_min, dsigma_max]
    of sigma - sigma_c, psi = beta_eff / alpha (S not measured)."""

    FIT = ("flow_collapse",)
    fit: str
    collapse: str
    psi: float
    inv_alpha: float
    sigma_c: float
    S: float = NAN
    beta_eff: float = NAN
    beta_eff_err: float = NAN
    dsigma_min: float = NAN
    dsigma_max: float = NAN
    scene: str = ""

    def describe(self) -> str:
        if self.collapse == "effective_beta":
            return f"effective beta = {self.beta_eff:.3g} +- {self.beta_eff_err:.2g}"
        return f"{self.collapse}: S = {self.S:.3g} at psi = {self.psi:.4g}, 1/alpha = {self.inv_alpha:.4g}"


RECORDS = (T0Fit, CollapseFit, MasterCurveFit, JohnsonSamwerFit, FlowCollapseFit)
BY_FIT = {name: record for record in RECORDS for name in record.FIT}


def record_of(row) -> Record:
    """The record of a fit table's row, by its ``fit`` column."""
    return BY_FIT[row["fit"]].from_row(row)
