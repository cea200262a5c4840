"""Analyses of flow curves: aggregation, the T = 0 fit, the thermal-rounding collapse."""
