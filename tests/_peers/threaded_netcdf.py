"""Result files written by threads while other threads read NetCDF files through xarray.

Run as ``python -m tests._peers.threaded_netcdf FOLDER ROUNDS WRITERS READERS`` (a crash of the
HDF5 library takes the whole process with it, so the test runs this in a subprocess). Each
round starts ``READERS`` threads that read every variable of their own file through xarray,
again and again, and ``WRITERS`` threads that each stream the synthetic run
(:mod:`tests._peers.results_synthetic`) with a :class:`~tetherdyn.io.netcdf.ResultWriter`; once
the writers are done, every file they wrote must read back identical to the in-memory Dataset.
Prints ``ok ROUNDS READS`` at the end (``READS``: whole passes of the readers over their files).

The readers' files are opened before the threads start: xarray reads the metadata of a file it
opens (``open_dataset``) without its lock, so two threads opening files at once can crash the
HDF5 library whatever tetherdyn does; reading data from an open Dataset holds xarray's lock.
"""

from __future__ import annotations

import sys
import threading
from pathlib import Path
from typing import Any

from tests._peers import results_synthetic as S

#: Steps of each written run, and steps per chunk (20 chunks, each a writer's call).
N_STEPS, CHUNK = 400, 20


def _write(path: Path, chunks: list[dict], errors: list[str]) -> None:
    from tetherdyn.io.netcdf import ResultWriter

    try:
        with ResultWriter(path, S.layout()) as w:
            for c in chunks:
                w.append(c)
    except Exception as exc:  # reported by the main thread
        errors.append(f"{path.name}: {exc!r}")


def _read(ds: Any, stop: threading.Event, passes: list[int], errors: list[str]) -> None:
    try:
        while not stop.is_set():
            for name in ds.data_vars:
                _ = ds[name].values  # cache=False: read from the file every time
            passes.append(1)
    except Exception as exc:  # reported by the main thread
        errors.append(f"reader: {exc!r}")


def _round(folder: Path, inputs: list[Any], chunks: list[dict], n_writers: int,
           errors: list[str], passes: list[int]) -> list[Path]:
    stop = threading.Event()
    outs = [folder / f"out{i}.nc" for i in range(n_writers)]
    readers = [threading.Thread(target=_read, args=(ds, stop, passes, errors)) for ds in inputs]
    writers = [threading.Thread(target=_write, args=(p, chunks, errors)) for p in outs]
    for t in (*readers, *writers):
        t.start()
    for t in writers:
        t.join()
    stop.set()
    for t in readers:
        t.join()
    return outs


def main(folder: Path, rounds: int, n_writers: int, n_readers: int) -> int:
    import xarray as xr

    from tetherdyn.io.netcdf import open_result, write_dataset
    from tetherdyn.model.result import assemble

    chunks = S.chunks(N_STEPS, size=CHUNK)
    ref = assemble(chunks, S.layout())
    inputs = []
    for j in range(n_readers):
        write_dataset(ref, folder / f"in{j}.nc")
        inputs.append(xr.open_dataset(folder / f"in{j}.nc", engine="netcdf4",
                                      decode_times=False, cache=False))
    errors: list[str] = []
    passes: list[int] = []
    for _ in range(rounds):
        for p in _round(folder, inputs, chunks, n_writers, errors, passes):
            if not open_result(p).identical(ref):
                errors.append(f"{p.name}: differs from the chunks written")
        if errors:
            sys.stdout.write("\n".join(errors) + "\n")
            return 1
    for ds in inputs:
        ds.close()
    sys.stdout.write(f"ok {rounds} {len(passes)}\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(Path(sys.argv[1]), *(int(a) for a in sys.argv[2:5])))
