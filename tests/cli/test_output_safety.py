"""``tetherdyn run`` loses no result and no input (issue 25, defects 2 and 3, output side).

One row per defect: an output that exists, is the case file, is a folder or cannot be written
is refused with exit code 2 before the start-up (no traceback, nothing touched); a file another
run is writing stops the second run with exit code 1; a case's ``name`` gives a plain file
name; SIGINT and SIGTERM during the start-up or the run end with a message, exit code 130 /
143, and a closed file with status ``interrupted`` holding every block written.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
import warnings
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest

from tetherdyn.cli.main import main
from tetherdyn.io.case import example_path, load_case
from tetherdyn.io.netcdf import InterruptedResultWarning, open_result
from tetherdyn.io.outputs import OutputBusyError, OutputLock, default_output_name, lock_path

CASE = "osu_sphere_test5"
DT = 0.066  # the case's time step [s]
#: Three steps, quiet.
SHORT = ["--duration", "0.198 s", "--no-progress", "--no-summary"]
#: A folder no one (root included) may write in.
UNWRITABLE = Path("/sys")


def _case_copy(folder: Path, file: str = "sphere.yaml", name: str | None = None) -> Path:
    """The bundled case copied to ``folder/file`` (optionally with another ``name``)."""
    text = example_path(CASE).read_text()
    if name is not None:
        text = text.replace(f"name: {CASE}\n", f"name: {name!r}\n")
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / file
    path.write_text(text)
    return path


def _existing(path: Path, text: str = "an earlier result\n") -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)
    return path


Setup = Callable[[Path], tuple[list[str], list[Path]]]
"""``tmp -> (arguments after "run", files that must stay unchanged)``."""


def _o_exists(tmp: Path) -> tuple[list[str], list[Path]]:
    out = _existing(tmp / "out.nc")
    return [CASE, "-o", str(out)], [out]


def _o_is_case(tmp: Path, force: bool = False) -> tuple[list[str], list[Path]]:
    case = _case_copy(tmp)
    return [str(case), "-o", str(case), *(["--force"] if force else [])], [case]


def _o_is_case_by_another_path(tmp: Path) -> tuple[list[str], list[Path]]:
    case = _case_copy(tmp)
    (tmp / "sub").mkdir()
    return [str(case), "-o", str(tmp / "sub" / ".." / case.name), "--force"], [case]


def _csv_exists(tmp: Path) -> tuple[list[str], list[Path]]:
    table = _existing(tmp / "out.csv")
    return [CASE, "-o", str(tmp / "out.nc"), "--csv", str(table)], [table]


def _csv_is_case(tmp: Path) -> tuple[list[str], list[Path]]:
    case = _case_copy(tmp)
    return [str(case), "-o", str(tmp / "out.nc"), "--csv", str(case), "--force"], [case]


def _csv_is_o(tmp: Path) -> tuple[list[str], list[Path]]:
    return [CASE, "-o", str(tmp / "out.nc"), "--csv", str(tmp / "out.nc")], []


def _o_is_folder(tmp: Path) -> tuple[list[str], list[Path]]:
    (tmp / "folder.nc").mkdir()
    return [CASE, "-o", str(tmp / "folder.nc"), "--force"], []


def _o_unwritable(tmp: Path) -> tuple[list[str], list[Path]]:
    return [CASE, "-o", str(UNWRITABLE / "tetherdyn-out.nc")], []


def _o_folder_uncreatable(tmp: Path) -> tuple[list[str], list[Path]]:
    return [CASE, "-o", str(UNWRITABLE / "tetherdyn-out" / "x.nc")], []


def _csv_unwritable(tmp: Path) -> tuple[list[str], list[Path]]:
    return [CASE, "-o", str(tmp / "out.nc"), "--csv", str(UNWRITABLE / "tetherdyn.csv")], []


def _same_name_default(tmp: Path) -> tuple[list[str], list[Path]]:
    # another case of the same name ran here first: its default output is <name>.nc
    earlier = _existing(tmp / "dup.nc", "the other case's result\n")
    case = _case_copy(tmp / "b", name="dup")
    return [str(case)], [earlier]


#: (defect, setup, exit code, stderr fragment). Each row leaves every listed file unchanged and
#: creates no result.
REFUSALS: list[tuple[str, Setup, int, str]] = [
    ("-o overwrites an existing file", _o_exists, 2,
     "the file exists; pass --force to replace it"),
    ("-o overwrites the case file", _o_is_case, 2, "is the case file of this run"),
    ("-o overwrites the case file, even with --force", lambda t: _o_is_case(t, force=True), 2,
     "not even with --force"),
    ("-o names the case file by another path", _o_is_case_by_another_path, 2,
     "is the case file of this run"),
    ("--csv overwrites an existing file", _csv_exists, 2, "--csv: "),
    ("--csv overwrites the case file, even with --force", _csv_is_case, 2,
     "is the case file of this run"),
    ("--csv and -o are the same file", _csv_is_o, 2, "the same file as -o"),
    ("-o is a folder", _o_is_folder, 2, "is a folder"),
    ("-o unwritable (PermissionError)", _o_unwritable, 2, "-o: /sys/tetherdyn-out.nc: cannot "
     "write in /sys"),
    ("-o in a folder that cannot be created", _o_folder_uncreatable, 2,
     "cannot create the folder"),
    ("--csv unwritable (PermissionError)", _csv_unwritable, 2, "--csv: /sys/tetherdyn.csv"),
    ("two cases of one name share the default <name>.nc", _same_name_default, 2,
     "dup.nc: the file exists"),
]


@pytest.mark.parametrize(("setup", "code", "fragment"),
                         [pytest.param(s, c, f, id=d) for d, s, c, f in REFUSALS])
def test_an_output_that_would_lose_data_is_refused(setup: Setup, code: int, fragment: str,
                                                   tmp_path: Path, monkeypatch,
                                                   capsys) -> None:
    monkeypatch.chdir(tmp_path)
    args, protected = setup(tmp_path)
    before = {p: p.read_bytes() for p in protected}
    listing = sorted(tmp_path.rglob("*"))
    assert main(["run", *args, *SHORT]) == code
    err = capsys.readouterr().err
    assert fragment in err and "Traceback" not in err
    for p, content in before.items():
        assert p.read_bytes() == content, p
    assert sorted(tmp_path.rglob("*")) == listing  # no result, no lock file left


@pytest.mark.parametrize("force", [False, True], ids=["plain", "--force"])
def test_a_file_another_run_is_writing_stops_the_second_run(force: bool, tmp_path: Path,
                                                            capsys) -> None:
    # defect 2: two runs writing one file both reported success; now the second stops at once
    out = tmp_path / "shared.nc"
    with OutputLock(out, "-o"):
        assert lock_path(out).exists()
        code = main(["run", CASE, "-o", str(out), *SHORT, *(["--force"] if force else [])])
        assert code == 1
        err = capsys.readouterr().err
        assert f"another run is writing this file (process {os.getpid()}" in err
        assert "Traceback" not in err
        with pytest.raises(OutputBusyError, match="another run is writing"):
            OutputLock(out).acquire()
    assert not out.exists() and not lock_path(out).exists()


def test_a_lock_left_by_a_killed_run_is_taken_over(tmp_path: Path) -> None:
    # SIGKILL leaves <out>.lock behind, but its flock went with the process
    out = tmp_path / "r.nc"
    lock_path(out).write_text("999999999 elsewhere\n")
    with OutputLock(out) as lock:
        assert lock.held and lock_path(out).read_text().split()[0] == str(os.getpid())
    assert not lock_path(out).exists()


@pytest.mark.parametrize(("name", "expected"), [
    ("../x", "x.nc"),                 # name: ../x wrote outside the folder
    ("../../etc/passwd", "etc_passwd.nc"),
    ("/tmp/abs", "tmp_abs.nc"),
    ("a/b\\c", "a_b_c.nc"),
    ("..", "sphere.nc"),              # nothing left: the case file's stem
    ("osu sphere: test 5", "osu_sphere_test_5.nc"),
    (CASE, f"{CASE}.nc"),
])
def test_the_default_output_is_a_plain_file_name_here(name: str, expected: str,
                                                      tmp_path: Path) -> None:
    from tetherdyn.cli.run import default_output

    case = load_case(_case_copy(tmp_path / "cases", name=name))
    out = default_output(case, str(case.source))
    assert out == Path(expected) and default_output_name(name, "sphere") == expected


def test_python_api_does_not_overwrite_either(tmp_path: Path) -> None:
    import tetherdyn

    out = _existing(tmp_path / "api.nc")
    with pytest.raises(tetherdyn.CaseError, match="pass overwrite=True to replace it"):
        tetherdyn.run(CASE, duration="0.198 s", output=out)
    case = _case_copy(tmp_path)
    with pytest.raises(tetherdyn.CaseError, match="is the case file"):
        tetherdyn.run(case, duration="0.198 s", output=case, overwrite=True)
    assert out.read_text() == "an earlier result\n"


def test_force_replaces_an_earlier_result(tmp_path: Path, capsys) -> None:
    out, table = _existing(tmp_path / "out.nc"), _existing(tmp_path / "out.csv")
    code = main(["run", CASE, "-o", str(out), "--csv", str(table), "--force", *SHORT])
    assert code == 0, capsys.readouterr().err
    ds = open_result(out)
    assert ds.attrs["status"] == "complete" and ds.sizes["time"] == 4
    assert table.read_text().startswith("time (s),")
    assert not lock_path(out).exists() and not lock_path(table).exists()
    assert not list(tmp_path.glob(".*partial"))


# -- signals ------------------------------------------------------------------------------


def _committed_steps(path: Path) -> int:
    """Steps committed to ``path`` (0 while it is missing or unreadable)."""
    if not path.exists():
        return 0
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            return int(open_result(path).sizes.get("time", 0))
    except (OSError, ValueError, KeyError):
        return 0


def _wait(cond: Callable[[], bool], proc: subprocess.Popen, timeout: float, what: str) -> None:
    t_end = time.monotonic() + timeout
    while time.monotonic() < t_end:
        if cond():
            return
        if proc.poll() is not None:
            raise AssertionError(f"the run ended (exit {proc.returncode}) before {what}: "
                                 f"{proc.communicate()[1]}")
        time.sleep(0.1)
    raise AssertionError(f"no {what} in {timeout} s")


def _default_sigint() -> None:
    """In the child: SIGINT as a terminal sends it (a test runner may have it ignored)."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


#: (signal, moment, exit code): the moment is "start-up" (the lock is taken, no block yet) or
#: "run" (the first block is in the file).
SIGNALS = [
    (signal.SIGTERM, "run", 143),  # defect 2: the file stayed "running", no message
    (signal.SIGINT, "run", 130),
    (signal.SIGINT, "start-up", 130),  # defect 3: a traceback
    (signal.SIGTERM, "start-up", 143),
]


@pytest.mark.parametrize(("sig", "moment", "code"), SIGNALS,
                         ids=[f"{s.name}-{m}" for s, m, _ in SIGNALS])
def test_a_stop_signal_closes_the_file_and_says_so(sig: signal.Signals, moment: str, code: int,
                                                   tmp_path: Path) -> None:
    out = tmp_path / "stopped.nc"
    proc = subprocess.Popen(
        [sys.executable, "-m", "tetherdyn.cli.main", "run", CASE, "-o", str(out),
         "--duration", "60 s", "--no-progress", "--no-summary"],
        stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
        preexec_fn=_default_sigint)
    try:
        if moment == "run":
            _wait(lambda: _committed_steps(out) > 0, proc, 900.0, "block in the file")
        else:
            _wait(lambda: lock_path(out).exists(), proc, 300.0, "lock file")
        proc.send_signal(sig)
        _, err = proc.communicate(timeout=300)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == code, err
    assert "Traceback" not in err and not lock_path(out).exists()
    if moment == "start-up":
        assert f"stopped by {sig.name}" in err and "during start-up" in err
        assert not out.exists()
        return
    assert f"interrupted by {sig.name}" in err
    with pytest.warns(InterruptedResultWarning, match="status 'interrupted'"):
        ds = open_result(out)  # closed by the run itself: not "running"
    assert ds.attrs["status"] == "interrupted"
    n = ds.sizes["time"]
    assert 1 <= n < int(60 / DT)
    np.testing.assert_allclose(ds["time"], DT * np.arange(n), rtol=1e-12)
    assert np.all(np.isfinite(ds["heave"])) and np.all(np.isfinite(ds["tension"]))
