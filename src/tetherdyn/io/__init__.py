"""tetherdyn.io."""
