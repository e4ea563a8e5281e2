"""Parameter studies and calibration of cases, run on Dask (``tetherdyn sweep``, ``calibrate``).

A study changes a case file's values by their key paths (:mod:`~tetherdyn.studies.keys`),
builds the set of cases to run (:mod:`~tetherdyn.studies.design`, every case validated before
anything runs) and runs them on a ``dask.distributed`` cluster (:mod:`~tetherdyn.studies.cluster`,
the tasks in :mod:`~tetherdyn.studies.tasks`). :func:`tetherdyn.studies.sweep.sweep` stacks the
runs' results along the varied keys in one NetCDF file (:mod:`~tetherdyn.studies.stack`);
:func:`tetherdyn.studies.calibrate.calibrate` fits coefficients to a measured record by least
squares, its objective evaluated in parallel (:mod:`~tetherdyn.studies.objective`).

The package is named ``studies``, not ``sweep``, so that the public function ``tetherdyn.sweep``
is never shadowed by a subpackage of the same name. Dask is imported inside the functions that
need it, so importing this package loads neither Dask nor the physics.
"""
