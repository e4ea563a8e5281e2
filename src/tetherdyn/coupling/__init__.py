"""tetherdyn.coupling."""
