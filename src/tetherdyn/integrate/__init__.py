"""tetherdyn.integrate: time-integration schemes as data and pure step kernels.

:mod:`~tetherdyn.integrate.schemes` (coefficients), :mod:`~tetherdyn.integrate.steps`
(predictor/corrector/RK kernels and the corrector error 3.58), :mod:`~tetherdyn.integrate.driver`
(a generic fixed-step loop for any compiled right-hand side), :mod:`~tetherdyn.integrate.newmark`
(the cable's Newmark-family relations).
"""
