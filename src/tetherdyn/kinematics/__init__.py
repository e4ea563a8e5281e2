"""tetherdyn.kinematics."""
