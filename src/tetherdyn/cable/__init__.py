"""tetherdyn.cable."""
