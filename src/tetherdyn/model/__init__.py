"""tetherdyn.model."""
