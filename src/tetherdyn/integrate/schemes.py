"""Integration schemes as data: the coefficients every stepper kernel reads.

Each scheme is a set of weights (scipy's Runge-Kutta classes keep their tableaux the same way);
the step kernels of :mod:`tetherdyn.integrate.steps` combine derivative values with them.

* Modified Euler / Heun (thesis 3.47-3.48): predictor ``y + h f_n`` (forward Euler), corrector
  ``y + h (f_n + f_{n+1})/2`` (trapezoidal), repeated to tolerance.
* Adams-Bashforth-Moulton 4 (thesis 3.53-3.54): predictor weights of
  ``f_n, f_{n-1}, f_{n-2}, f_{n-3}`` = (55, -59, 37, -9)/24; corrector weights of
  ``f_{n+1}, f_n, f_{n-1}, f_{n-2}`` = (9, 19, -5, 1)/24.
* Classical Runge-Kutta 4 (reference): Butcher tableau ``RK4_A, RK4_B, RK4_C``.

References
----------
E. Hairer, S. P. Norsett, G. Wanner, *Solving Ordinary Differential Equations I*, 2nd ed.,
Springer (1993), sections II.1 and III.1. C. F. Gerald, P. O. Wheatley, *Applied Numerical
Analysis*, 4th ed., Addison-Wesley (1989).
"""

from __future__ import annotations

import numpy as np

from tetherdyn.enums import IntegrationScheme

#: Heun corrector weights of ``(f_n, f_{n+1})`` (3.48) [-].
HEUN_CORRECTOR = np.array([0.5, 0.5])
#: Adams-Bashforth 4 predictor weights of ``(f_n, f_{n-1}, f_{n-2}, f_{n-3})`` (3.53) [-].
AB4_PREDICTOR = np.array([55.0, -59.0, 37.0, -9.0]) / 24.0
#: Adams-Moulton 4 corrector weights of ``(f_{n+1}, f_n, f_{n-1}, f_{n-2})`` (3.54) [-].
AM4_CORRECTOR = np.array([9.0, 19.0, -5.0, 1.0]) / 24.0
#: Classical RK4 tableau: stage matrix, weights, nodes [-].
RK4_A = np.array(
    [[0.0, 0.0, 0.0, 0.0], [0.5, 0.0, 0.0, 0.0], [0.0, 0.5, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0]]
)
RK4_B = np.array([1.0, 2.0, 2.0, 1.0]) / 6.0
RK4_C = np.array([0.0, 0.5, 0.5, 1.0])

#: Theoretical global order of accuracy of each scheme.
ORDER = {IntegrationScheme.HEUN: 2, IntegrationScheme.ABM4: 4, IntegrationScheme.RK4: 4}

#: User-facing names (``scheme: heun``) of the scheme codes.
SCHEME_NAMES = {
    "heun": IntegrationScheme.HEUN,
    "modified_euler": IntegrationScheme.HEUN,
    "abm4": IntegrationScheme.ABM4,
    "adams_moulton": IntegrationScheme.ABM4,
    "rk4": IntegrationScheme.RK4,
}


def scheme_code(name: str | int) -> int:
    """Integer code of a scheme given by name (``'heun'``, ``'abm4'``, ``'rk4'``) or code.

    Raises
    ------
    tetherdyn.errors.InputError
        If the name is unknown.
    """
    from tetherdyn.errors import InputError

    if isinstance(name, IntegrationScheme):
        return int(name)
    if isinstance(name, int) and name in {int(s) for s in IntegrationScheme}:
        return name
    key = str(name).strip().lower()
    if key not in SCHEME_NAMES:
        raise InputError("scheme", name, f"one of {sorted(SCHEME_NAMES)}")
    return int(SCHEME_NAMES[key])
