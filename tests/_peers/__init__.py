"""Helper modules shared by the test modules and the benchmarks (no tests here).

- :mod:`~tests._peers.cable_peers`: side-by-side harness of a line against MoorDyn v2 and
  MoorPy, and the cable cases of ``benchmarks/bench_cable.py``;
- :mod:`~tests._peers.coupled_peers`: side-by-side harness of a coupled buoy against MoorDyn v2;
- :mod:`~tests._peers.coupling_cases`: builders of the coupled cases (thesis sphere, two-leg
  disc, submerged spheres) of the verification tests and the coupled benchmarks;
- :mod:`~tests._peers.results_synthetic`: synthetic chunks of a coupled run with closed-form
  motions, for the results, I/O and plot tests.

Import them as ``from tests._peers import cable_peers`` or
``from tests._peers.coupling_cases import two_leg_disc``; under pytest the repository root is on
``sys.path`` (see ``tests/__init__.py``), a benchmark puts it there through
``benchmarks/_root.py``.
"""
