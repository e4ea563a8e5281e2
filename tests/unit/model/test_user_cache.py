"""Solved stream-function waves are kept on disk and read back bit for bit; a damaged, foreign or
unwritable cache is no error."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from tetherdyn.errors import InputError
from tetherdyn.model import user_cache
from tetherdyn.waves import nonlinear

# a steep, short-order wave: a solve of about 0.1 s
WAVE = dict(height=1.5, period=6.0, depth=20.0, g=9.81, order=8)


@pytest.fixture
def folder(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    waves = tmp_path / "waves"
    waves.mkdir()
    monkeypatch.setattr(user_cache, "cache_folder", lambda name: waves)
    return waves


def _same(a: nonlinear.FourierWave, b: nonlinear.FourierWave) -> bool:
    fa, fb = dataclasses.asdict(a), dataclasses.asdict(b)
    ca, cb = fa.pop("coefficients"), fb.pop("coefficients")
    return fa == fb and ca.dtype == cb.dtype and np.array_equal(ca, cb)


def _counting_solver(monkeypatch: pytest.MonkeyPatch) -> list[int]:
    calls: list[int] = []
    solve = nonlinear.stream_function

    def counted(*args: object, **kw: object) -> nonlinear.FourierWave:
        calls.append(1)
        return solve(*args, **kw)  # type: ignore[arg-type]

    monkeypatch.setattr(nonlinear, "stream_function", counted)
    return calls


def test_second_call_reads_the_file_and_equals_the_solve(folder: Path,
                                                         monkeypatch: pytest.MonkeyPatch):
    direct = nonlinear.stream_function(**WAVE)
    calls = _counting_solver(monkeypatch)
    first = user_cache.stream_function(**WAVE)
    files = sorted(folder.glob("*.json"))
    second = user_cache.stream_function(**WAVE)
    assert len(calls) == 1 and len(files) == 1
    assert sorted(folder.glob("*.json")) == files  # read, not written again
    assert _same(first, direct) and _same(second, direct)


def test_other_inputs_are_other_files(folder: Path):
    user_cache.stream_function(**WAVE)
    user_cache.stream_function(**{**WAVE, "height": 1.4})
    assert len(list(folder.glob("*.json"))) == 2
    assert (user_cache.stream_function_key(**WAVE)
            != user_cache.stream_function_key(**{**WAVE, "order": None}))


@pytest.mark.parametrize("damage", ["truncate", "foreign"])
def test_damaged_or_foreign_file_is_solved_again(folder: Path, damage: str,
                                                 monkeypatch: pytest.MonkeyPatch):
    direct = user_cache.stream_function(**WAVE)
    (path,) = folder.glob("*.json")
    if damage == "truncate":  # as a process killed while writing would leave it
        path.write_text(path.read_text()[:40])
    else:  # a file of the same name for other inputs (a hash collision)
        path.write_text(path.read_text().replace("order=8", "order=9"))
    calls = _counting_solver(monkeypatch)
    again = user_cache.stream_function(**WAVE)
    assert len(calls) == 1 and _same(again, direct)
    assert _same(user_cache.stream_function(**WAVE), direct)  # the file was written anew
    assert len(calls) == 1


def test_no_folder_solves_every_time(monkeypatch: pytest.MonkeyPatch):
    monkeypatch.setattr(user_cache, "cache_folder", lambda name: None)
    calls = _counting_solver(monkeypatch)
    user_cache.stream_function(**WAVE)
    user_cache.stream_function(**WAVE)
    assert len(calls) == 2


def test_a_refused_wave_is_not_stored(folder: Path):
    with pytest.raises(InputError, match="breaking"):
        user_cache.stream_function(**{**WAVE, "height": 15.0})
    assert not list(folder.iterdir())
