"""tetherdyn.integrate."""
