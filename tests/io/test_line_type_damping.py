"""The line type's internal damping ``ba`` in a case file: units, range, law, errors by key."""

from __future__ import annotations

from pathlib import Path

import pytest

from tetherdyn.io.case import example_path, load_case
from tetherdyn.io.errors import CaseError
from tetherdyn.model.compile_lines import compile_line_type

LAW = "    law: {kind: elastic, ea: 5.0e8}   # N (worked example B)\n"


def _case(tmp_path: Path, extra: str, law: str = LAW) -> Path:
    text = example_path("chain_catenary").read_text(encoding="utf-8")
    assert LAW in text
    path = tmp_path / "case.yaml"
    path.write_text(text.replace(LAW, law + extra), encoding="utf-8")
    return path


def test_ba_with_units_reaches_the_line_type(tmp_path):
    case = load_case(_case(tmp_path, "    ba: 2 kN*s\n"))
    assert case.line_types["chain"].ba == 2000.0
    assert compile_line_type(case.line_types["chain"], "chain").ba == 2000.0


def test_ba_defaults_to_none(tmp_path):
    assert load_case(_case(tmp_path, "")).line_types["chain"].ba == 0.0


@pytest.mark.parametrize(("extra", "law", "words"), [
    ("    ba: -0.8\n", LAW, "damping ratio"),
    ("    ba: 1 m\n", LAW, "axial damping"),
    ("    ba: 1e4\n", "    law: {kind: polynomial, coefficients: [5.0e8, 1.0e9]}\n",
     "elastic law only"),
])
def test_bad_ba_is_an_error_at_its_key(tmp_path, extra, law, words):
    with pytest.raises(CaseError) as info:
        load_case(_case(tmp_path, extra, law))
    text = str(info.value)
    assert "line_types.chain.ba" in text and words in text, text
