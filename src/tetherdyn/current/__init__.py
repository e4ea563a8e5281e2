"""tetherdyn.current."""
