"""The analysis figures and theory entries are checked before any job, with the key and the value."""

import pytest
import test_config
from test_config import mutated

from yielding import config as ycfg

BAD = {
    "collapse of one temperature": (
        (("figures", "fig13_collapse"), {"kind": "collapse_quality", "scenes": ["pt_smooth"]}),
        ["figures.fig13_collapse.scenes[0] = 'pt_smooth'", "2 or more temperatures > 0"],
    ),
    "two collapse fits of one scene": (
        (("figures", "fig13_collapse"), {"kind": "collapse_quality", "scenes": ["pt_cuspy"]}),
        ["fig13_collapse", "fig12_collapse_pt_cuspy already fits this scene"],
    ),
    "inverted search box": (
        (("figures", "fig12_collapse_pt_cuspy", "psi_range"), [2.0, 1.0]),
        ["figures.fig12_collapse_pt_cuspy.psi_range = [2.0, 1.0]", "0 < low < high"],
    ),
    "unknown collapse key": (
        (("figures", "fig12_collapse_pt_cuspy", "window"), 3),
        ["figures.fig12_collapse_pt_cuspy", "window"],
    ),
    "master curve of a scene without theory": (
        (("scenes", "pt_smooth", "theory"), None),
        ["figures.fig09_log23.scenes[0] = 'pt_smooth'", "has none"],
    ),
    "master curve of a scene without T > 0": (
        (("figures", "fig09_log23", "scenes"), ["pt_tau"]),
        ["fig09_log23.scenes[0] = 'pt_tau'", "needs T = 0 and T > 0"],
    ),
    "js form without strain rates": ((("figures", "fig08_JS_form", "gdot"), None), ["figures.fig08_JS_form", "gdot"]),
    "theory without psi": ((("scenes", "pt_cuspy", "theory", "psi"), None), ["scenes.pt_cuspy.theory", "psi"]),
    "negative theory exponent": (
        (("scenes", "pt_cuspy", "theory", "inv_alpha"), -0.5),
        ["scenes.pt_cuspy.theory.inv_alpha = -0.5"],
    ),
    "unknown paper value": (
        (("scenes", "pt_cuspy", "theory", "paper", "tau"), 1.0),
        ["scenes.pt_cuspy.theory.paper", "tau"],
    ),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_analysis_config_is_refused_with_key_and_value(case, monkeypatch):
    """test_config's check of a bad config, on these cases."""
    monkeypatch.setitem(test_config.BAD, case, BAD[case])
    test_config.test_bad_config_is_refused_with_key_and_value(case)


def test_effective_beta_needs_the_scenes_T0_curve():
    config = mutated(("figures", "fig11_1pla1intermedia", "effective_beta"), [1.0e-4, 5.0e-3])
    assert ycfg.validate(config)["figures"]["fig11_1pla1intermedia"]["effective_beta"] == [1.0e-4, 5.0e-3]
    config["scenes"]["pt_omega"]["temperatures"] = [0.01, 0.03]
    config["figures"]["fig11_1pla1intermedia"]["sigma_c"] = 0.3
    with pytest.raises(ycfg.ConfigError, match=r"figures.fig11_1pla1intermedia.effective_beta: needs T = 0"):
        ycfg.validate(config)


def test_theory_and_analysis_defaults_are_filled_in():
    config = ycfg.validate(mutated(("scenes", "pt_omega", "theory"), {"psi": 1.1, "inv_alpha": 0.6}))
    assert config["scenes"]["pt_omega"]["theory"]["paper"] == {}
    fig = config["figures"]["fig12_collapse_pt_cuspy"]
    assert fig["psi_range"] == [0.25, 2.5] and fig["min_snr"] == 3.0 and fig["bootstrap"] == 20


def _schema_default(sub) -> object:
    """A schema default as the analysis reads it: +-1e300 is an open bound, lists are tuples."""
    value = sub["default"]
    if isinstance(value, float) and abs(value) >= 1e300:
        return float("inf") if value > 0 else -float("inf")
    return tuple(value) if isinstance(value, list) else value


def test_the_analysis_defaults_are_the_schema_s():
    """The fit functions' own defaults (for a caller outside the workflow) say what the schema
    says: one meaning of each default, as a mutation of either shows."""
    import inspect

    from yielding.analysis.collapse_curves import selected_rows
    from yielding.analysis.collapse_fit import fit_collapse
    from yielding.analysis.collapse_settings import SEARCH as COLLAPSE_SEARCH
    from yielding.analysis.collapse_settings import SELECTION as COLLAPSE_SELECTION
    from yielding.analysis.fits import fit_t0

    defs = ycfg.load_schema()["$defs"]
    figure = next(
        b["then"]["properties"]
        for b in defs["figure"]["allOf"]
        if b["if"]["properties"]["kind"].get("const") == "collapse_quality"
    )
    fit_T0 = defs["scene"]["properties"]["fit_T0"]["properties"]
    pairs = [
        (selected_rows, {k: k for k in COLLAPSE_SELECTION}, figure),
        (fit_collapse, COLLAPSE_SEARCH, figure),
        (fit_t0, {k: k for k in fit_T0}, fit_T0),
    ]
    checked = 0
    for func, names, props in pairs:
        signature = inspect.signature(func).parameters
        for key, arg in names.items():
            default = signature[arg].default
            assert _schema_default(props[key]) == (tuple(default) if isinstance(default, tuple) else default), key
            checked += 1
    assert checked == len(COLLAPSE_SELECTION) + len(COLLAPSE_SEARCH) + len(fit_T0)
