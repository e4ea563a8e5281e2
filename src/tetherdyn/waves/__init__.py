"""tetherdyn.waves."""
