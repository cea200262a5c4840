"""The paper's figures, a module per kind (:mod:`yielding.figure_kinds` names them), each drawing
its panels with :func:`output.save`; exponents.py and sizes.py draw the studies' figures."""
