"""JSON Schema of case files (``tetherdyn schema``), for editors and external validators.

Quantities accept a number or a string with units (``"2.42 ft"``), so their schema is
``number | string``; units, dimensions and ranges are checked by tetherdyn itself
(``tetherdyn check``), and each quantity's ``description`` says its dimension.
"""

from __future__ import annotations

from typing import Any

from tetherdyn import __version__
from tetherdyn.model.case import Case

SCHEMA_DIALECT = "https://json-schema.org/draft/2020-12/schema"


def case_json_schema() -> dict[str, Any]:
    """The JSON Schema (draft 2020-12) of a tetherdyn case file."""
    schema = Case.model_json_schema(mode="validation")
    out: dict[str, Any] = {"$schema": SCHEMA_DIALECT,
                           "$id": "https://tetherdyn.invalid/schema/case.json",
                           "title": "tetherdyn case file",
                           "description": f"Case file of tetherdyn {__version__}."}
    out.update({k: v for k, v in schema.items() if k != "title"})
    return out
