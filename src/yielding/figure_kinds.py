"""The figure kinds, a record each: how a kind draws, the files the workflow feeds it, the scene
fits it draws, what the config check asks of it, and which fit records the report states for it.

A kind is named in the schema's ``figure.kind`` enum with a branch of its own in ``figure.allOf``
(its keys); ``tests/test_figure_kinds.py`` holds the two to :data:`KINDS`. Drawing imports
matplotlib and pandas, so :meth:`FigureKind.draw` imports its module when called: the config
check, which every job runs, imports neither.
"""

import dataclasses
import importlib
from collections.abc import Callable

from . import layout
from .analysis.records import CollapseFit, FlowCollapseFit, Record, T0Fit
from .checks import ordered, positive_range
from .errors import ConfigError
from .keys import fmt
from .scenes import grid_values


@dataclasses.dataclass(frozen=True)
class FigureKind:
    """:meth:`draw` draws from ``inputs(results, fig, spec, scenes)``, the files in the order it
    reads them; ``fits``: the fit tables of each of its scenes it draws
    (``layout.fit`` names, made by the fit rules, gathered by the summary); ``check(fig, spec,
    scenes)`` raises :class:`ConfigError` where its scenes cannot give the figure;
    ``one_per_scene``: its scenes' fits take their settings from it, so no other figure of the
    kind may show them; ``judged``: the summary judges it against the paper; ``reports``: the
    records whose rows (among its inputs) the report states."""

    name: str
    inputs: Callable[[str, str, dict, dict], list[str]]
    check: Callable[[str, dict, dict], None]
    fits: tuple[str, ...] = ()
    one_per_scene: bool = False
    judged: bool = True
    reports: tuple[type[Record], ...] = ()

    def draw(self, name: str, spec: dict, inputs: list[str], pdf: str) -> None:
        """Draw figure ``name`` with the kind's function, ``yielding.figures.KIND.KIND``, imported
        here and not before."""
        getattr(importlib.import_module(f"{__package__}.figures.{self.name}"), self.name)(name, spec, inputs, pdf)


def _where(fig: str, spec: dict, i: int = 0) -> str:
    return f"figures.{fig}.scenes[{i}] = {spec['scenes'][i]!r}"


def _flow_collapse_inputs(results, fig, spec, scenes):
    """The flow curve, the figure's own fit (S, effective beta), the T = 0 fit where there is T = 0."""
    scene = spec["scenes"][0]
    t0 = [layout.fit(results, scene, "T0")] if 0 in scenes[scene]["temperatures"] else []
    return [layout.flowcurve(results, scene), layout.figure_fit(results, scene, fig), *t0]


def _check_flow_collapse(fig, spec, scenes):
    temps = scenes[spec["scenes"][0]]["temperatures"]
    if not any(T > 0 for T in temps):
        raise ConfigError(f"config key {_where(fig, spec)}: a collapse needs temperatures > 0, the scene has {temps}")
    if spec.get("sigma_c", "fit") == "fit" and 0 not in temps:
        raise ConfigError(f"config key {_where(fig, spec)}: sigma_c = 'fit' needs T = 0 in the scene's temperatures")
    positive_range(spec, f"figures.{fig}", "effective_beta")
    if "effective_beta" in spec and 0 not in temps:
        raise ConfigError(f"config key figures.{fig}.effective_beta: needs T = 0 in the scene's temperatures")


def _trajectory_inputs(results, fig, spec, scenes):
    """A run at each strain rate of the scene (``yielding trajectory``)."""
    return [layout.trajectory(results, fig, fmt(g)) for g in grid_values(scenes[spec["scenes"][0]]["gdot"])]


def _check_trajectory(fig, spec, scenes):
    scene = scenes[spec["scenes"][0]]
    if scene["model"] != "pt" or scene["temperatures"] != [0] or scene["params"]["a"] != 0:
        raise ConfigError(
            f"config key {_where(fig, spec)}: a trajectory figure draws a pt scene with temperatures [0], a = 0"
        )


def _scene_fit_inputs(*extra: str):
    """Inputs of an analysis figure: each scene's flow curve, its :attr:`FigureKind.fits`, ``extra``."""

    def inputs(results, fig, spec, scenes):
        names = (*KINDS[spec["kind"]].fits, *extra)
        return [
            path
            for s in spec["scenes"]
            for path in [layout.flowcurve(results, s), *(layout.fit(results, s, n) for n in names)]
        ]

    return inputs


def _check_collapse_quality(fig, spec, scenes):
    for low, high in (("gdot_min", "gdot_max"), ("sigma_min", "sigma_max")):
        ordered(spec, f"figures.{fig}", low, high)
    for key in ("psi_range", "inv_alpha_range"):
        positive_range(spec, f"figures.{fig}", key)
    for i, name in enumerate(spec["scenes"]):
        temps = scenes[name]["temperatures"]
        if sum(T > 0 for T in temps) < 2:
            raise ConfigError(
                f"config key {_where(fig, spec, i)}: a collapse fit needs 2 or more temperatures > 0, "
                f"the scene has {temps}"
            )


def _check_scaled(fig, spec, scenes):
    """A figure that scales with the theory's exponents from the T = 0 fit: T = 0, T > 0 and a theory."""
    for i, name in enumerate(spec["scenes"]):
        temps = scenes[name]["temperatures"]
        if 0 not in temps or not any(T > 0 for T in temps):
            raise ConfigError(
                f"config key {_where(fig, spec, i)}: a {spec['kind']} figure needs T = 0 and T > 0, "
                f"the scene has {temps}"
            )
        if "theory" not in scenes[name]:
            raise ConfigError(
                f"config key {_where(fig, spec, i)}: a {spec['kind']} figure scales with the scene's theory, "
                "and it has none"
            )


KINDS = {
    kind.name: kind
    for kind in (
        FigureKind(
            "flow_collapse",
            _flow_collapse_inputs,
            _check_flow_collapse,
            reports=(FlowCollapseFit, T0Fit),
        ),
        FigureKind("trajectory", _trajectory_inputs, _check_trajectory),
        FigureKind(
            "collapse_quality",
            _scene_fit_inputs("collapse_landscape"),
            _check_collapse_quality,
            fits=("collapse",),
            one_per_scene=True,
            judged=False,
            reports=(CollapseFit,),
        ),
        FigureKind(
            "js_form",
            _scene_fit_inputs(),
            _check_scaled,
            fits=("T0", "johnson_samwer"),
            one_per_scene=True,
            reports=(T0Fit,),
        ),
        FigureKind(
            "master_curve",
            _scene_fit_inputs(),
            _check_scaled,
            fits=("T0", "master_curve"),
            reports=(T0Fit,),
        ),
    )
}


def check_figures(config: dict) -> None:
    """Each figure's scenes exist and can give it (its kind's check); a scene's fits that take
    their settings from a figure have one figure."""
    scenes, shown = config["scenes"], {}
    for fig, spec in config["figures"].items():
        for i, scene in enumerate(spec["scenes"]):
            if scene not in scenes:
                raise ConfigError(
                    f"config key figures.{fig}.scenes[{i}] = {scene!r}: no such scene (scenes: {sorted(scenes)})"
                )
        kind = KINDS[spec["kind"]]
        kind.check(fig, spec, scenes)
        for i, name in enumerate(spec["scenes"] if kind.one_per_scene else ()):
            if (kind.name, name) in shown:
                raise ConfigError(
                    f"config key {_where(fig, spec, i)}: figure {shown[kind.name, name]} already fits this scene "
                    f"({kind.name})"
                )
            shown[kind.name, name] = fig
