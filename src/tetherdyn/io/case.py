"""Loading case files: YAML -> validated :class:`~tetherdyn.model.case.Case`, errors in user terms.

* :func:`load_case` reads a file (YAML 1.2, strictly and within limits:
  :mod:`tetherdyn.io.yaml_strict`), or the bundled example of that name,
  validates it strictly and raises one :class:`CaseError` listing **every** problem (key path,
  value, what is allowed); checks that compile parts of the case (:mod:`tetherdyn.model.checks`)
  run once the schema is satisfied, the buoy's physics checks once its own section is.
* :func:`validate_case` does the same for an already-parsed mapping.
* :func:`build_environment` compiles the environment (reading a wave record if there is one);
  errors from the physics are reported with the ``environment.`` prefix.
* :func:`resolve_case_path` accepts a file path or the name of a bundled example.
* A MoorDyn input file (v1 or v2, recognised by its ``--- LINE TYPES ---`` header) given to
  :func:`load_case` is converted to a case in memory
  (:func:`tetherdyn.io.moordyn_case.load_deck_case`), what has no equivalent logged by name.
* A result file of ``tetherdyn run`` (NetCDF) given to :func:`load_case` gives the case it was
  run with (its ``case`` attribute: :func:`tetherdyn.io.stored_case.load_result_case`).
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path
from typing import Any

from pydantic import ValidationError

from tetherdyn.errors import InputError
from tetherdyn.io.errors import CaseError, did_you_mean, format_validation_error, show
from tetherdyn.io.moordyn_deck import is_moordyn_deck
from tetherdyn.io.record import read_record
from tetherdyn.io.yaml_strict import LIMITS, parse_case_text
from tetherdyn.model.case import Case
from tetherdyn.model.checks import case_problems, with_section_problems
from tetherdyn.model.compile import compile_environment
from tetherdyn.model.environment import RecordedSea

__all__ = ["CaseError", "load_case", "validate_case", "build_environment", "read_case_data",
           "example_names", "example_path", "resolve_case_path"]


def read_case_data(path: str | Path) -> Any:
    """The parsed YAML of ``path`` (:func:`~tetherdyn.io.yaml_strict.parse_case_text`: YAML 1.2,
    no duplicate keys, within :data:`~tetherdyn.io.yaml_strict.LIMITS`); missing files, syntax
    errors and files beyond the limits raise :class:`CaseError`."""
    p = Path(path)
    if not p.is_file():
        what = "is a directory, not a case file" if p.is_dir() else "file not found"
        raise CaseError([f"{p}: {what}"], source=str(p))
    try:
        size = p.stat().st_size
        if size > LIMITS.max_bytes:
            raise CaseError([f"{p}: {size} bytes; a case file may have at most "
                             f"{LIMITS.max_bytes} bytes"], source=str(p))
        text = p.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise CaseError([f"{p}: cannot read: {exc}"], source=str(p)) from None
    return parse_case_text(text, source=str(p))


def validate_case(data: Any, base_dir: str | Path | None = None,
                  source: str | None = None) -> Case:
    """Validate a parsed case mapping.

    Parameters
    ----------
    data : dict
        The case as parsed from YAML.
    base_dir : path, optional
        Folder against which relative paths (wave records) resolve; default: the current folder.
    source : str, optional
        Name of the file, for messages.

    Raises
    ------
    CaseError
        With every problem found.
    """
    if not isinstance(data, dict):
        raise CaseError([f"(top level): {show(data)}: a case file must be a mapping with at "
                         "least an 'environment' section"], source=source)
    ctx = {"base_dir": Path(base_dir) if base_dir is not None else Path.cwd()}
    try:
        try:
            case = Case.model_validate(data, context=ctx)
        except ValidationError as exc:
            problems = with_section_problems(format_validation_error(exc, Case, data), data,
                                             ctx)
            raise CaseError(problems, source=source) from None
        problems = case_problems(case)
    except OSError as exc:  # a file name the system refuses (too long, ...): still bad input
        raise CaseError([_file_problem(data, exc)], source=source) from None
    if problems:
        raise CaseError(problems, source=source)
    return case


def _file_problem(data: Any, exc: OSError) -> str:
    """``key.path: 'name': cannot use this file: reason`` for the value naming ``exc``'s file."""
    target = str(exc.filename or "")
    reason = exc.strerror or str(exc)
    stack: list[tuple[str, Any]] = [("", data)]
    while stack:
        path, node = stack.pop()
        if isinstance(node, dict):
            stack.extend((f"{path}.{k}" if path else str(k), v) for k, v in node.items())
        elif isinstance(node, list):
            stack.extend((f"{path}[{i}]", v) for i, v in enumerate(node))
        elif isinstance(node, str) and node and target.endswith(node):
            return f"{path}: {show(node[:60])}: cannot use this file: {reason}"
    return f"(a file name): cannot use the file {show(target[-60:])}: {reason}"


def load_case(path: str | Path) -> Case:
    """Read and validate the case file ``path``, or the bundled example so named.

    ``path`` is resolved by :func:`resolve_case_path` (``"osu_sphere_test5"`` names the bundled
    example when no such file exists here); see :func:`validate_case` for the checks. A MoorDyn
    input file is read as a case (:func:`tetherdyn.io.moordyn_case.load_deck_case`), and a result
    file as the case it was run with (:func:`tetherdyn.io.stored_case.load_result_case`).

    Raises
    ------
    CaseError
        With every problem found (a missing file, YAML syntax, the schema, the checks).
    """
    p = resolve_case_path(path)
    if is_moordyn_deck(p):
        from tetherdyn.io.moordyn_case import load_deck_case

        return load_deck_case(p)
    from tetherdyn.io.stored_case import is_result_file, load_result_case

    if is_result_file(p):
        return load_result_case(p)
    data = read_case_data(p)
    case = validate_case(data, base_dir=p.resolve().parent, source=str(p))
    return case.with_source(p)


def build_environment(case: Case) -> Any:
    """The physics :class:`~tetherdyn.waves.environment.Environment` of ``case``.

    Reads the wave record if ``waves.kind`` is ``record``. Physics input errors are re-raised as
    :class:`CaseError` with the ``environment.`` prefix (values in SI).
    """
    waves = case.environment.waves
    record = read_record(waves, case.base_dir) if isinstance(waves, RecordedSea) else None
    try:
        return compile_environment(case, record=record)
    except CaseError:
        raise
    except InputError as exc:
        src = None if case.source is None else str(case.source)
        raise CaseError([f"environment.{exc.field}: {show(exc.value)} (SI): {exc.allowed}"],
                        source=src) from None


# -- bundled examples ----------------------------------------------------------------------------

def _examples_dir() -> Any:
    return resources.files("tetherdyn") / "examples"


def example_names() -> list[str]:
    """Names (file stems) of the bundled example cases."""
    return sorted(p.name[:-5] for p in _examples_dir().iterdir() if p.name.endswith(".yaml"))


def example_path(name: str) -> Path:
    """Path of the bundled example ``name`` (``osu_sphere_test5`` or ``osu_sphere_test5.yaml``)."""
    stem = name[:-5] if name.endswith(".yaml") else name
    if stem not in example_names():
        names = example_names()
        raise CaseError([f"{name}: no such file or bundled example{did_you_mean(stem, names)} "
                         f"(examples: {', '.join(names)})"])
    return Path(str(_examples_dir() / f"{stem}.yaml"))


def resolve_case_path(arg: str | Path) -> Path:
    """``arg`` if it is an existing file (or looks like a path), else the bundled example named so.

    ``osu_sphere_test5`` and ``osu_sphere_test5.yaml`` name the bundled example when no such
    file exists in the current folder.
    """
    p = Path(arg)
    if p.exists() or len(p.parts) > 1:
        return p
    stem = p.name[:-5] if p.name.endswith(".yaml") else p.name
    if stem in example_names():
        return example_path(stem)
    if p.suffix in (".yaml", ".yml"):
        return p  # load_case reports the missing file
    return example_path(stem)  # raises with the list of examples
