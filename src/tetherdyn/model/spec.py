"""Base class of every case-file section (strict: unknown keys are errors)."""

from __future__ import annotations

from typing import Annotated

from annotated_types import Ge
from pydantic import BaseModel, ConfigDict, Strict


class Spec(BaseModel):
    """A strict case-file section: unknown keys are rejected, values are validated on assignment."""

    model_config = ConfigDict(extra="forbid", validate_assignment=True, populate_by_name=False,
                              use_attribute_docstrings=False)


#: An integer written as an integer (``5``, not ``5.0``, ``"5"`` or ``true``).
StrictInt = Annotated[int, Strict()]
#: A non-negative strict integer (seeds).
NonNegativeInt = Annotated[int, Strict(), Ge(0)]
#: A positive strict integer (counts).
PositiveInt = Annotated[int, Strict(), Ge(1)]
