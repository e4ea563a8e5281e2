"""tetherdyn.plotting."""
