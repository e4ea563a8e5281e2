"""tetherdyn.cli."""
