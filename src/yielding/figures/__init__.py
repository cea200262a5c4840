"""The paper's figures, by kind: each draws its panels with :func:`output.save`."""

from .collapse_quality import collapse_quality
from .flow_collapse import flow_collapse
from .js_form import js_form
from .master_curve import master_curve
from .trajectory import trajectory

FIGURES = {
    "flow_collapse": flow_collapse,
    "trajectory": trajectory,
    "collapse_quality": collapse_quality,
    "js_form": js_form,
    "master_curve": master_curve,
}
