"""The paper's figures, by kind: each draws its panels with :func:`output.save`."""

from .flow_collapse import flow_collapse
from .trajectory import trajectory

FIGURES = {"flow_collapse": flow_collapse, "trajectory": trajectory}
