"""The cases of a study (``tetherdyn.studies.design``): ``--vary`` values read as the case file
reads them, ranges, design tables, and their cross product."""

from __future__ import annotations

from pathlib import Path

import pytest

from tetherdyn.io.errors import CaseError
from tetherdyn.studies.design import TABLE_DIM, Design, parse_vary, read_table


def test_values_are_read_as_the_case_file_reads_them():
    f = parse_vary("environment.waves.height=2 ft, 2.5 ft")
    assert f.dim == "environment.waves.height"
    assert f.levels == (("2 ft",), ("2.5 ft",))
    f = parse_vary("lines[0].n_points=21,31")
    assert f.levels == ((21,), (31,)) and all(type(v[0]) is int for v in f.levels)
    f = parse_vary("solver.formulation=large_angle,small_angle")
    assert f.levels == (("large_angle",), ("small_angle",))
    assert parse_vary("buoy.added_mass.C_A26=-0.5,1e-1").levels == ((-0.5,), (0.1,))


def test_ranges():
    f = parse_vary("buoy.added_mass.C_A26=-0.5:0.5:3")
    assert f.levels == ((-0.5,), (0.0,), (0.5,))
    f = parse_vary("environment.waves.height=1 ft:2 ft:3")
    assert f.levels == (("1.0 ft",), ("1.5 ft",), ("2.0 ft",))
    assert f.given == ("1 ft", "1.5 ft", "2 ft")
    assert parse_vary("lines[0].n_points=11:31:3").levels == ((11,), (21,), (31,))
    assert parse_vary("a.b=0:1:1").levels == ((0,),)
    for bad, match in (("a.b=0:1:0", "count"), ("a.b=0:1:x", "count"),
                       ("a.b=1 ft:2 m:3", "one unit"), ("a.b=x:2:3", "START:STOP:COUNT")):
        with pytest.raises(CaseError, match=match):
            parse_vary(bad)


def test_malformed_vary():
    for bad in ("environment.waves.height", "=1,2", "a.b=1,,2"):
        with pytest.raises(CaseError):
            parse_vary(bad)


def test_cross_product_in_c_order():
    d = Design((parse_vary("a.x=1,2"), parse_vary("a.y=10,20,30")))
    assert d.shape == (2, 3) and d.size == 6 and d.dims == ("a.x", "a.y")
    idx = list(d.indices())
    assert idx[:4] == [(0, 0), (0, 1), (0, 2), (1, 0)]
    assert [v for _, v in d.values((1, 2))] == [2, 30]
    assert d.describe((1, 2)) == "a.x=2, a.y=30"
    with pytest.raises(CaseError, match="varied in two --vary options"):
        Design((parse_vary("a.x=1,2"), parse_vary("a.x=3")))
    with pytest.raises(CaseError, match="at least one key"):
        Design(())


def test_csv_table_with_units_in_the_header(tmp_path: Path):
    p = tmp_path / "design.csv"
    p.write_text("environment.waves.height [ft],environment.waves.period,solver.formulation\n"
                 "2,3 s,large_angle\n# a comment\n2.5,3.5,small_angle\n")
    f = read_table(p)
    assert f.dim == TABLE_DIM and f.size == 2
    assert [k.text for k in f.keys] == ["environment.waves.height", "environment.waves.period",
                                        "solver.formulation"]
    assert f.levels == (("2 ft", "3 s", "large_angle"), ("2.5 ft", 3.5, "small_angle"))
    p.write_text("a.b,a.c\n1\n")
    with pytest.raises(CaseError, match="1 cells; the header has 2"):
        read_table(p)


def test_yaml_table(tmp_path: Path):
    p = tmp_path / "design.yaml"
    p.write_text("cases:\n"
                 "  - environment.waves.height: 2 ft\n    lines[0].length: 2.5 ft\n"
                 "  - environment.waves.height: 3 ft\n    lines[0].length: 2.4 ft\n")
    f = read_table(p)
    assert f.levels == (("2 ft", "2.5 ft"), ("3 ft", "2.4 ft"))
    assert f.describe(1) == "environment.waves.height=3 ft, lines[0].length=2.4 ft"
    p.write_text("- {a.b: 1}\n- {a.c: 2}\n")
    with pytest.raises(CaseError, match="same keys as the first"):
        read_table(p)
    with pytest.raises(CaseError, match="file not found"):
        read_table(tmp_path / "none.csv")
