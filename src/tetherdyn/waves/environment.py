"""Python-level construction of the packed environment (see :mod:`tetherdyn.waves.field`)."""

from __future__ import annotations

from tetherdyn.waves.field import empty_env

__all__ = ["empty_env"]
