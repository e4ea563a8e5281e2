"""tetherdyn.buoy."""
