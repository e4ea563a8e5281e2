"""The pint registry's parsed definitions are cached on disk, and a damaged cache is no error."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

from tetherdyn.model import units


@pytest.fixture
def cache(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    folder = tmp_path / "pint"
    folder.mkdir()
    monkeypatch.setattr(units, "registry_cache_folder", lambda: folder)
    return folder


def _ft(reg: Any) -> float:
    return float(reg.Quantity(2.42, "ft").to("m").magnitude)


def test_registry_writes_then_reads_its_cache(cache: Path):
    first = units._strict_registry()
    written = sorted(cache.glob("*.pickle"))
    assert written
    second = units._strict_registry()
    assert sorted(cache.glob("*.pickle")) == written
    assert _ft(first) == _ft(second) == pytest.approx(2.42 * 0.3048, rel=1e-15)


def test_damaged_cache_falls_back_and_is_removed(cache: Path):
    units._strict_registry()
    for f in cache.glob("*.pickle"):
        f.write_bytes(f.read_bytes()[:50])  # as a process killed while writing leaves it
    reg = units._strict_registry()
    assert _ft(reg) == pytest.approx(2.42 * 0.3048, rel=1e-15)
    assert not cache.exists()  # the next process writes it anew
    with pytest.raises(ValueError, match="not the ASCII minus"):
        reg.Quantity("\u22121 m")  # the strict grammar holds on the fallback registry too
