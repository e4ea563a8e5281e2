"""JSON Schema export and the generated input reference stay in step with the models."""

from __future__ import annotations

import json
from pathlib import Path

import jsonschema

from tetherdyn.io.docgen import input_reference
from tetherdyn.io.schema import case_json_schema, model_schema, packaged_model_schema
from tetherdyn.model.environment import CURRENT_KINDS, WAVE_KINDS

DOCS = Path(__file__).resolve().parents[2] / "docs" / "input-reference.md"


def test_schema_is_draft_2020_12_and_lists_every_kind():
    schema = case_json_schema()
    jsonschema.Draft202012Validator.check_schema(schema)
    text = str(schema)
    for kind in WAVE_KINDS + CURRENT_KINDS:
        assert f"'{kind}'" in text


def test_packaged_schema_is_the_models_schema():
    # src/tetherdyn/io/case.schema.json is the output of `python -m tetherdyn.io.schema`;
    # regenerate it when the models change.
    assert json.dumps(packaged_model_schema()) == json.dumps(model_schema())  # keys in order


def test_schema_accepts_unit_strings_and_numbers():
    v = jsonschema.Draft202012Validator(case_json_schema())
    ok = {"units": "US", "environment": {"depth": "11.3 ft", "waves": {
        "kind": "stream_function", "height": 2.5, "period": "3 s", "heading": 0}}}
    assert not list(v.iter_errors(ok))
    assert list(v.iter_errors({**ok, "units": "imperial"}))


def test_input_reference_is_generated_from_schema():
    # docs/input-reference.md is the output of `python -m tetherdyn.io.docgen`; regenerate it
    # when the schema changes.
    assert DOCS.read_text(encoding="utf-8") == input_reference()
