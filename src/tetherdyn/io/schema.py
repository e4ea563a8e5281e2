"""JSON Schema of case files (``tetherdyn schema``), for editors and external validators.

Quantities accept a number or a string with units (``"2.42 ft"``), so their schema is
``number | string``; units, dimensions and ranges are checked by tetherdyn itself
(``tetherdyn check``), and each quantity's ``description`` says its dimension.

The schema of the models is shipped as data, :data:`SCHEMA_FILE` next to this module, so that
``tetherdyn schema`` prints it without building the pydantic models (a quarter of a second).
It is the output of ``python -m tetherdyn.io.schema``; a test checks that it matches the
models, so regenerate it when they change::

    python -m tetherdyn.io.schema > src/tetherdyn/io/case.schema.json
"""

from __future__ import annotations

import json
from importlib import resources
from typing import Any

SCHEMA_DIALECT = "https://json-schema.org/draft/2020-12/schema"
#: The models' schema (without this module's header), in the package.
SCHEMA_FILE = "case.schema.json"


def model_schema() -> dict[str, Any]:
    """The JSON Schema of :class:`~tetherdyn.model.case.Case`, built from the models."""
    from tetherdyn.model.case import Case

    schema = Case.model_json_schema(mode="validation")
    return {k: v for k, v in schema.items() if k != "title"}


def packaged_model_schema() -> dict[str, Any]:
    """The models' schema as shipped in :data:`SCHEMA_FILE`."""
    text = (resources.files("tetherdyn.io") / SCHEMA_FILE).read_text(encoding="utf-8")
    out: dict[str, Any] = json.loads(text)
    return out


def case_json_schema(body: dict[str, Any] | None = None) -> dict[str, Any]:
    """The JSON Schema (draft 2020-12) of a tetherdyn case file.

    Parameters
    ----------
    body : dict, optional
        The models' schema (default: :func:`packaged_model_schema`).
    """
    from tetherdyn import __version__

    out: dict[str, Any] = {"$schema": SCHEMA_DIALECT,
                           "$id": "https://tetherdyn.invalid/schema/case.json",
                           "title": "tetherdyn case file",
                           "description": f"Case file of tetherdyn {__version__}."}
    out.update(packaged_model_schema() if body is None else body)
    return out


if __name__ == "__main__":  # pragma: no cover
    print(json.dumps(model_schema(), indent=2))  # noqa: T201
