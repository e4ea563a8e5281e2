"""tetherdyn.statics."""
