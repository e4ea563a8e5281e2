"""tetherdyn.kinematics: Euler parameters, orientation conversions and body-point kinematics.

Modules: :mod:`~tetherdyn.kinematics.euler_parameters` (A, G, L, rates; thesis 3.1-3.21),
:mod:`~tetherdyn.kinematics.orientation` (rotation vector, Tait-Bryan angles, matrix to
quaternion), :mod:`~tetherdyn.kinematics.points` (large- and small-angle point kinematics).
"""
