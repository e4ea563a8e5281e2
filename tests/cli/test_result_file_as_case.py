"""A result file is a case file, and CF-clean (issue 24, part 5).

References: a re-run's bit-for-bit equality with the first run (every variable); the CF
conventions 1.11 (section 4.4: a time coordinate's units are ``<unit> since <date>`` and its
standard name is ``time``; 2.6.2: ``history`` is an audit trail of the programs that wrote the
file; 3.5: ``flag_values`` and ``flag_meanings`` of a status variable, one word per value), and
the IOOS compliance checker's CF 1.11 suite where it is installed.
"""

from __future__ import annotations

import contextlib
import json
import re
import subprocess
import sys
from collections.abc import Iterator
from datetime import UTC, datetime, timedelta
from importlib.metadata import version
from pathlib import Path
from typing import Any

import netCDF4
import numpy as np
import pytest
import xarray as xr

from tetherdyn.cli.main import main
from tetherdyn.enums import LineStatus
from tetherdyn.io.case import load_case
from tetherdyn.io.errors import CaseError
from tetherdyn.io.netcdf import open_result
from tetherdyn.io.stored_case import case_text

CASE = "osu_sphere_test5"
QUIET = ["--no-progress", "--no-summary"]
#: ISO 8601 UTC date and time to the second, then the command (CF 2.6.2's audit trail line).
HISTORY_LINE = re.compile(r"^(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ): (.+)$")


@pytest.fixture(scope="module")
def runs(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Any]:
    """``first``: a short run of a bundled case; ``again``: ``first`` run again as the case."""
    d = tmp_path_factory.mktemp("rerun")
    first, again = d / "first.nc", d / "again.nc"
    started = datetime.now(tz=UTC).replace(microsecond=0)
    with pytest.MonkeyPatch.context() as mp:  # the history's date is the clock's, not a set one
        mp.delenv("SOURCE_DATE_EPOCH", raising=False)
        assert main(["run", CASE, "--duration", "0.66 s", "-o", str(first), *QUIET]) == 0
        assert main(["run", str(first), "-o", str(again), *QUIET]) == 0
    return {"first": first, "again": again, "started": started}


@contextlib.contextmanager
def _netcdf(path: Path, mode: str = "r") -> Iterator[netCDF4.Dataset]:
    """``path`` opened with netCDF4, under xarray's netCDF-C/HDF5 lock, closed after.

    netCDF-C and HDF5 are not thread-safe and netCDF4 releases the GIL in its calls: an xarray
    file that another thread closes meanwhile (an earlier test's, finalised by the garbage
    collector in a thread of rich or dask) crashed the pytest-xdist worker with a segmentation
    fault. xarray takes this lock around every netCDF4 call it makes.
    """
    from xarray.backends.netCDF4_ import NETCDF4_PYTHON_LOCK

    with NETCDF4_PYTHON_LOCK, netCDF4.Dataset(path, mode) as nc:
        yield nc


def _attribute(path: Path, name: str) -> str:
    """Global attribute ``name`` of ``path``, the file closed again."""
    with _netcdf(path) as nc:
        return str(nc.getncattr(name))


def _same_data(a_path: Path, b_path: Path) -> None:
    """Every variable of the two results equal, floats bit for bit (NaN padding included)."""
    with open_result(a_path) as a, open_result(b_path) as b:
        assert set(a.variables) == set(b.variables)
        for name in a.variables:
            x, y = a[name].values, b[name].values
            assert x.dtype == y.dtype and x.shape == y.shape, name
            if x.dtype.kind == "f":
                assert x.tobytes() == y.tobytes(), name
            else:
                assert (x == y).all(), name


def test_a_result_run_again_gives_the_same_numbers_bit_for_bit(runs) -> None:
    a, b = open_result(runs["first"]), open_result(runs["again"])
    assert a.sizes["time"] == b.sizes["time"] == 11  # t = 0 and 10 steps of 0.066 s
    assert set(a.variables) == set(b.variables)
    for name in a.variables:
        x, y = a[name].values, b[name].values
        assert x.dtype == y.dtype and x.shape == y.shape, name
        if x.dtype.kind == "f":  # bit for bit: the same float64 bytes, NaN padding included
            assert x.tobytes() == y.tobytes(), name
        else:
            assert (x == y).all(), name
        assert a[name].attrs.keys() == b[name].attrs.keys(), name
    # the same case, settings (time step, duration) and versions; only the history differs
    for key in a.attrs.keys() - {"history"}:
        assert str(a.attrs[key]) == str(b.attrs[key]), key


def test_the_stored_case_is_a_case_file(runs, tmp_path: Path, capsys) -> None:
    text = _attribute(runs["first"], "case")
    assert "[m]" not in text  # units with the values, not in the keys
    extracted = tmp_path / "case.yaml"
    extracted.write_text(text)
    assert main(["check", "-q", str(extracted)]) == 0
    assert case_text(load_case(extracted)) == text
    assert case_text(load_case(CASE)) == text  # the bundled case, resolved
    # the result file itself, where a case is expected
    assert main(["check", "-q", str(runs["first"])]) == 0
    assert main(["statics", str(runs["first"])]) == 0
    assert "line 'tether'" in capsys.readouterr().out


def test_python_runs_a_result_file_again(runs) -> None:
    import tetherdyn

    case = tetherdyn.load_case(runs["first"])
    assert case.source == runs["first"].resolve() and case.solver.duration == 99.0  # the case's
    result = tetherdyn.run(runs["first"])  # the run's time step and duration, not the case's
    assert result.n_steps == 11
    ref = open_result(runs["first"])
    for name in ("heave", "pitch", "tension", "shape_position"):
        assert result.dataset[name].values.tobytes() == ref[name].values.tobytes(), name


def test_an_older_result_with_units_in_the_keys_is_read(runs, tmp_path: Path) -> None:
    import shutil

    import yaml

    older = tmp_path / "older.nc"
    shutil.copyfile(runs["first"], older)
    annotated = yaml.safe_dump(load_case(CASE).resolved_with_units(), sort_keys=False,
                               allow_unicode=True, width=100)
    assert "depth [m]:" in annotated
    with _netcdf(older, "a") as nc:
        nc.setncattr("case", annotated)  # what files written before the change hold
    assert case_text(load_case(older)) == case_text(load_case(CASE))


def test_check_writes_the_case_of_a_result(runs, tmp_path: Path) -> None:
    out = tmp_path / "extracted.yaml"
    assert main(["check", "-q", str(runs["first"]), "--case-file", str(out)]) == 0
    assert out.read_text() == _attribute(runs["first"], "case")


def test_a_netcdf_file_that_is_not_a_result_is_not_a_case(tmp_path: Path, capsys) -> None:
    other = tmp_path / "other.nc"
    xr.Dataset({"x": ("t", np.arange(3.0))}).to_netcdf(other)
    assert main(["check", str(other)]) == 2
    assert "not a tetherdyn result (no global attribute 'case')" in capsys.readouterr().err


def test_time_is_a_cf_time_coordinate(runs) -> None:
    with _netcdf(runs["first"]) as nc:
        t = nc.variables["time"]
        assert t.standard_name == "time" and t.axis == "T"
        assert re.fullmatch(r"seconds since \d{4}-\d\d-\d\d \d\d:\d\d:\d\d", t.units)
        assert nc.variables["shape_time"].units == t.units
        seconds = t[:].data
    # 10 steps of 0.066 s from t = 0 (the step is not exact in binary: rounding only)
    np.testing.assert_allclose(seconds, 0.066 * np.arange(11), rtol=0, atol=1e-15)
    with xr.open_dataset(runs["first"], decode_times=False) as ds:
        np.testing.assert_array_equal(ds["time"].values, seconds)  # plain seconds, as before
    with xr.open_dataset(runs["first"]) as ds:  # CF decoding: the reference date plus seconds
        ref = np.datetime64(t.units.split(" since ")[1].replace(" ", "T"), "ns")
        got = (ds["time"].values - ref) / np.timedelta64(1, "s")
        np.testing.assert_allclose(got, seconds, rtol=0, atol=1e-6)  # ns resolution


def test_history_has_the_command_and_the_date(runs) -> None:
    for key, command in (("first", f"tetherdyn run {CASE} --duration '0.66 s' -o "
                                   f"{runs['first']} --no-progress --no-summary"),
                         ("again", f"tetherdyn run {runs['first']} -o {runs['again']} "
                                   "--no-progress --no-summary")):
        history = _attribute(runs[key], "history")
        m = HISTORY_LINE.fullmatch(history)
        assert m and m.group(2) == command, history
        when = datetime.strptime(m.group(1), "%Y-%m-%dT%H:%M:%SZ").replace(tzinfo=UTC)
        assert runs["started"] <= when <= datetime.now(tz=UTC) + timedelta(seconds=1)


def test_source_date_epoch_sets_the_date(monkeypatch) -> None:
    from tetherdyn.io.provenance import history_line

    monkeypatch.setenv("SOURCE_DATE_EPOCH", "86400")  # one day after 1970-01-01 00:00 UTC
    assert history_line("x") == "1970-01-02T00:00:00Z: x"
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "tomorrow")
    with pytest.raises(CaseError, match="SOURCE_DATE_EPOCH: 'tomorrow'"):
        history_line("x")


def test_status_variables_carry_their_codes(runs) -> None:
    with _netcdf(runs["first"]) as nc:
        for name, codes in (("line_status", {s.value: s.name.lower() for s in LineStatus}),
                            ("not_converged", {0: "converged",
                                               1: "accepted_without_convergence"})):
            v = nc.variables[name]
            values, meanings = list(v.flag_values), v.flag_meanings.split()
            assert v.flag_values.dtype == v.dtype, name  # CF 3.5: the variable's type
            assert dict(zip(values, meanings, strict=True)) == codes, name
            assert set(np.unique(v[:])) <= set(values), name


def test_dependency_versions_are_recorded(runs) -> None:
    got = json.loads(_attribute(runs["first"], "dependency_versions"))
    for name in ("numpy", "numba", "scipy", "xarray", "netCDF4", "pydantic"):
        assert got[name] == version(name), name
    assert got["netcdf-c"] == netCDF4.__netcdf4libversion__
    assert got["hdf5"] == netCDF4.__hdf5libversion__


#: The IOOS checker's CF 1.11 suite on a file, in its own process: its netCDF4 calls take no
#: lock, so they never run beside the test process's (see :func:`_netcdf`).
CF_CHECK = """
import sys
from compliance_checker.runner import CheckSuite, ComplianceChecker

CheckSuite.load_all_available_checkers()
passed, errors = ComplianceChecker.run_checker(
    sys.argv[1], ["cf:1.11"], verbose=0, criteria="strict", output_filename=sys.argv[2],
    output_format="json")
print(int(passed), int(errors))
"""


def test_the_cf_checker_passes_the_file(runs, tmp_path: Path) -> None:
    pytest.importorskip("compliance_checker")
    report = tmp_path / "cf.json"
    proc = subprocess.run([sys.executable, "-c", CF_CHECK, str(runs["first"]), str(report)],
                          capture_output=True, text=True, timeout=600, check=False)
    assert proc.returncode == 0, proc.stderr
    passed, errors = (bool(int(x)) for x in proc.stdout.split()[-2:])
    results = json.loads(report.read_text())["cf:1.11"]
    assert passed, results
    assert results["scored_points"] == results["possible_points"], results
    # the checker's own exceptions (it prints them): its monotonicity check subtracts the
    # values of every coordinate and fails on our string label coordinates (component, leg,
    # end); it scores nothing for them
    raised = [ln for ln in proc.stderr.splitlines() if ln.startswith("cf:")]
    assert all("check_coordinate_variables_strict_monotonicity" in ln for ln in raised), raised
    assert bool(raised) == errors


def _record_case(folder: Path) -> Path:
    """The bundled sphere case with the bundled record's sea (``record_example``), in
    ``folder`` with ``record_example.csv`` beside it, referred to by a relative path."""
    import shutil

    import yaml

    from tetherdyn.io.case import example_path

    folder.mkdir(parents=True)
    shutil.copyfile(example_path("record_example").with_suffix(".csv"),
                    folder / "record_example.csv")
    data = yaml.safe_load(example_path(CASE).read_text())
    record = yaml.safe_load(example_path("record_example").read_text())
    assert record["environment"]["waves"]["file"] == "record_example.csv"  # relative
    data["environment"]["waves"] = record["environment"]["waves"]
    data["name"] = "sphere_record"
    case = folder / "sphere_record.yaml"
    case.write_text(yaml.safe_dump(data, sort_keys=False))
    return case


def test_a_result_reads_its_files_from_any_folder(tmp_path: Path, monkeypatch) -> None:
    cases, results, third = tmp_path / "cases", tmp_path / "out", tmp_path / "third"
    case = _record_case(cases)
    third.mkdir()
    monkeypatch.delenv("SOURCE_DATE_EPOCH", raising=False)
    monkeypatch.chdir(tmp_path)
    first = results / "x.nc"
    assert main(["run", "cases/sphere_record.yaml", "--duration", "0.66 s", "-o", "out/x.nc",
                 *QUIET]) == 0
    stored = _attribute(first, "case")
    record = (cases / "record_example.csv").resolve()
    assert f"file: {record}\n" in stored  # absolute, resolved against the case's folder
    # a decoy of the same name beside the result: the record with every elevation halved
    decoy = results / "record_example.csv"
    decoy.write_text("\n".join(
        ln if ln.startswith("#") or "," not in ln or not ln[0].isdigit()
        else f"{ln.split(',')[0]},{0.5 * float(ln.split(',')[1])!r}"
        for ln in record.read_text().splitlines()) + "\n")
    assert decoy.read_text() != record.read_text()
    monkeypatch.chdir(third)  # neither the case's folder nor the result's
    assert main(["run", str(first), "-o", "again.nc", *QUIET]) == 0
    _same_data(first, third / "again.nc")  # the record, not the decoy
    assert _attribute(third / "again.nc", "case") == stored
    # the case a result gives (check --case-file) works wherever it is put
    extracted = third / "sub" / "case.yaml"
    assert main(["check", "-q", str(first), "--case-file", str(extracted)]) == 0
    assert extracted.read_text() == stored
    assert main(["run", str(extracted), "--duration", "0.66 s", "-o", "from_extracted.nc",
                 *QUIET]) == 0  # a case file: its own duration unless told (the result's)
    _same_data(first, third / "from_extracted.nc")
    # the decoy is a valid record that changes the run: had it been read, the data would differ
    assert main(["run", str(_decoy_case(case, decoy)), "--duration", "0.66 s", "-o",
                 "decoy.nc", *QUIET]) == 0
    with open_result(first) as a, open_result(third / "decoy.nc") as b:
        assert a["heave"].values.tobytes() != b["heave"].values.tobytes()


def _decoy_case(case: Path, decoy: Path) -> Path:
    """``case`` with its record replaced by ``decoy`` (an absolute path), beside it."""
    import yaml

    data = yaml.safe_load(case.read_text())
    data["environment"]["waves"]["file"] = str(decoy)
    out = case.with_name("decoy.yaml")
    out.write_text(yaml.safe_dump(data, sort_keys=False))
    return out


def test_a_bad_source_date_epoch_is_an_input_error(tmp_path: Path, monkeypatch, capsys) -> None:
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "tomorrow")
    out = tmp_path / "x.nc"
    assert main(["run", CASE, "--duration", "0.66 s", "-o", str(out), *QUIET]) == 2
    err = capsys.readouterr().err
    assert "SOURCE_DATE_EPOCH: 'tomorrow'" in err and "whole number of seconds" in err, err
    assert "the run failed" not in err and not out.exists()  # refused before the run


def test_every_file_field_is_written_absolute() -> None:
    """Every spec field that holds a path relative to the case file is one the stored case
    makes absolute (:data:`tetherdyn.model.resolve.PATH_FIELDS`)."""
    import tetherdyn.model.case  # noqa: F401  (every section's specs defined)
    from tetherdyn.model.resolve import PATH_FIELDS
    from tetherdyn.model.spec import Spec

    def subclasses(cls: type) -> set[type]:
        out = set(cls.__subclasses__())
        return out.union(*(subclasses(c) for c in out)) if out else out

    found = {(cls.__name__, name) for cls in subclasses(Spec)
             for name, info in cls.model_fields.items()
             if "relative to the case" in (info.description or "")}
    assert {name for _, name in found} <= PATH_FIELDS, found
    assert len(found) >= 6, found  # the record, two tables, a vessel's, the cache, the output


def test_an_older_result_with_relative_paths_is_read(runs, tmp_path: Path) -> None:
    import shutil

    case = _record_case(tmp_path / "cases")
    older = tmp_path / "cases" / "older.nc"
    shutil.copyfile(runs["first"], older)
    relative = case_text(load_case(case), relative=True)
    assert "file: record_example.csv\n" in relative  # as results written before hold it
    with _netcdf(older, "a") as nc:
        nc.setncattr("case", relative)
    c = load_case(older)  # the relative path against the result's folder
    assert c.environment.waves.path(c.base_dir) == (case.parent / "record_example.csv").resolve()
    assert case_text(c) == case_text(load_case(case))  # written absolute again
