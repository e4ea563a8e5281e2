"""tetherdyn.analysis."""
