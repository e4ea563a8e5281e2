"""A wave record is read within bounds, and every bad file is the field's error (issue 25):
a file past :data:`MAX_RECORD_BYTES` or :data:`MAX_RECORD_SAMPLES`, not UTF-8, not CSV, or
with a bad row gives a ``CaseError`` naming ``environment.waves.file``, never a traceback or a
run out of memory; ``tetherdyn check`` exits 2 with it."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from tetherdyn.cli.main import main
from tetherdyn.io import record
from tetherdyn.io.case import example_path
from tetherdyn.io.errors import CaseError
from tetherdyn.io.record import MAX_RECORD_BYTES, read_record, write_record
from tetherdyn.model.environment import RecordedSea

FIELD = "environment.waves.file: 'r.csv'"


def _spec(folder: Path) -> RecordedSea:
    """The record ``r.csv`` of ``folder`` (which must exist: the schema checks it)."""
    return RecordedSea.model_validate({"kind": "record", "file": "r.csv"},
                                      context={"base_dir": folder})


def _good(path: Path, n: int = 64) -> None:
    t = 0.1 * np.arange(n)
    write_record(path, t, 0.2 * np.sin(t), comment="a test record")


def test_a_good_record_reads_back(tmp_path: Path) -> None:
    _good(tmp_path / "r.csv")
    t, eta = read_record(_spec(tmp_path), tmp_path)
    assert t.size == 64 and np.allclose(eta, 0.2 * np.sin(t), atol=1e-6)


def test_a_file_past_the_byte_limit_is_refused_unread(tmp_path: Path) -> None:
    path = tmp_path / "r.csv"
    with path.open("wb") as fh:  # sparse: the size is checked before anything is read
        fh.truncate(MAX_RECORD_BYTES + 1)
    with pytest.raises(CaseError) as exc:
        read_record(_spec(tmp_path), tmp_path)
    (msg,) = exc.value.messages
    assert msg.startswith(f"{FIELD}: {MAX_RECORD_BYTES + 1} bytes; a record file may have at "
                          f"most {MAX_RECORD_BYTES} bytes")


def test_a_record_past_the_sample_limit_is_refused(tmp_path: Path,
                                                   monkeypatch: pytest.MonkeyPatch) -> None:
    # the limit lowered to 100 samples: the same code path as 10^6 + 1, without 23 MB of file
    monkeypatch.setattr(record, "MAX_RECORD_SAMPLES", 100)
    _good(tmp_path / "r.csv", 100)
    assert read_record(_spec(tmp_path), tmp_path)[0].size == 100
    _good(tmp_path / "r.csv", 101)
    with pytest.raises(CaseError) as exc:
        read_record(_spec(tmp_path), tmp_path)
    assert exc.value.messages == [f"{FIELD}: more than 100 samples (line 103); a record may "
                                  "have at most that many: shorten it or resample"]


#: (what, file content, start of the message after the field).
BAD_FILES = [
    ("not UTF-8", b"time,elevation\n\xff\xfe,1\n", "not a text file in UTF-8 (byte 15"),
    ("a field past the CSV reader's limit", b"time,elevation\n" + b"1" * 200_000 + b",1\n",
     "not a CSV file (field larger than field limit"),
    ("a row that is not numbers", b"time,elevation\n0,1\n0.1,x\n", "line 3 is not two numbers"),
    ("no header", b"# only a comment\n", "the file has no header row"),
]


@pytest.mark.parametrize(("content", "start"), [pytest.param(c, s, id=w) for w, c, s in
                                                BAD_FILES])
def test_a_bad_file_is_the_fields_error(tmp_path: Path, content: bytes, start: str) -> None:
    (tmp_path / "r.csv").write_bytes(content)
    with pytest.raises(CaseError) as exc:
        read_record(_spec(tmp_path), tmp_path)
    (msg,) = exc.value.messages
    assert msg.startswith(f"{FIELD}: {start}"), msg


def test_check_exits_2_on_a_record_that_is_not_utf8(tmp_path: Path, capsys) -> None:
    data = yaml.safe_load(example_path("record_example").read_text())
    data["environment"]["waves"]["file"] = "r.csv"
    (tmp_path / "case.yaml").write_text(yaml.safe_dump(data))
    (tmp_path / "r.csv").write_bytes(b"time,elevation\n\xff\xfe,1\n")
    assert main(["check", str(tmp_path / "case.yaml")]) == 2
    err = capsys.readouterr().err
    assert "environment.waves.file: 'r.csv': not a text file in UTF-8" in err
    assert "Traceback" not in err
