"""Fixtures of the command-line tests."""

from __future__ import annotations

import pytest


@pytest.fixture(scope="package")
def loopback_dask(tmp_path_factory: pytest.TempPathFactory):
    """A ``dask scheduler`` and two ``dask worker`` processes on loopback
    (:func:`tests._peers.dask_cluster.start_cluster`), shared by the study tests that leave it
    whole (the worker-kill test starts its own), ended after the last test."""
    pytest.importorskip("distributed")
    from tests._peers.dask_cluster import start_cluster

    cluster = start_cluster(tmp_path_factory.mktemp("dask"))
    yield cluster
    cluster.stop()
