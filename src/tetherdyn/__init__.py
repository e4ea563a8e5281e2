"""tetherdyn: coupled dynamics of tethered buoys and mooring lines in waves and currents.

Cables are solved by the direct integration method (a Newmark-like time discretization turning
each step into a two-point boundary-value problem in arc length, solved by shooting); buoys are
rigid bodies with hydrostatics, Morison and Froude-Krylov loads. See ``docs/`` for the theory.
"""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("tetherdyn")
except PackageNotFoundError:  # pragma: no cover - running from a source tree without install
    __version__ = "0.0.0+unknown"

__all__ = ["__version__"]
