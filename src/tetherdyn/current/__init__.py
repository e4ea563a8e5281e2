"""Steady current profiles (uniform, power law, piecewise linear) and their kernel."""

from tetherdyn.current.profile import CurrentProfile, current_speed, pack_current, profile_speed

__all__ = ["CurrentProfile", "current_speed", "pack_current", "profile_speed"]
