"""What tetherdyn keeps in the user's cache folder for the next process.

The folder is ``<user cache>/tetherdyn`` (``$XDG_CACHE_HOME/tetherdyn``, by default
``~/.cache/tetherdyn`` on Linux; :func:`cache_folder`). It holds

* ``pint/``: pint's parsed unit definitions (:func:`tetherdyn.model.units.registry_cache_folder`);
* ``waves/``: solved stream-function waves (:func:`stream_function`), one small JSON file each.

Everything in it can be deleted at any time: it is written again when next needed. A folder that
cannot be created or written means no cache, never an error.

A stream-function wave is solved by raschii's Fenton solver inside a secant iteration on the
length (:func:`tetherdyn.waves.nonlinear.stream_function`): about 1 s for the bundled
``osu_sphere_test5``, which ``tetherdyn check`` and every run of the case would pay again. The
solution is a pure function of the height, period, depth, gravity and order, of raschii's
version and of the source of the two modules that compute it (``waves/nonlinear.py``,
``waves/dispersion.py``, whose linear length starts the iteration), so a file named by a hash of
all of these is reused as is: the same Fourier coefficients, bit for bit. Only solutions are
stored; an input the solver refuses is solved (and refused) every time.
"""

from __future__ import annotations

import hashlib
import json
import os
from functools import cache
from importlib.util import find_spec
from pathlib import Path
from typing import Any

__all__ = ["cache_folder", "stream_function", "stream_function_key"]

#: Modules whose source the solution of a stream-function wave depends on.
_WAVE_SOURCES = ("tetherdyn.waves.nonlinear", "tetherdyn.waves.dispersion")
#: Scalar fields of :class:`tetherdyn.waves.nonlinear.FourierWave`, stored with the coefficients.
_SCALARS = ("k", "omega", "celerity", "length", "period", "crest", "trough")


def cache_folder(name: str) -> Path | None:
    """The writable folder ``<user cache>/tetherdyn/<name>``, created if needed, or ``None``.

    ``None`` when it cannot be created or written, or without ``platformdirs`` (a dependency of
    pint since 0.24).
    """
    try:
        import platformdirs
    except ImportError:  # pragma: no cover
        return None
    folder = platformdirs.user_cache_path("tetherdyn", appauthor=False) / name
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError:
        return None
    return folder if os.access(folder, os.W_OK) else None


@cache
def _sources_digest() -> str:
    """Hash of raschii's version and of the source files in :data:`_WAVE_SOURCES`."""
    import raschii

    h = hashlib.sha1(f"raschii {raschii.__version__};".encode())
    for name in _WAVE_SOURCES:
        spec = find_spec(name)
        origin = spec.origin if spec is not None else None
        h.update(f"{name}:".encode())
        h.update(Path(origin).read_bytes() if origin else b"?")
    return h.hexdigest()


def _inputs(height: float, period: float, depth: float, g: float, order: int | None) -> str:
    """The inputs of a solve, exactly (floats in hexadecimal)."""
    return (f"height={float(height).hex()} period={float(period).hex()} "
            f"depth={float(depth).hex()} g={float(g).hex()} order={order}")


def stream_function_key(height: float, period: float, depth: float, g: float,
                        order: int | None) -> str:
    """The name of the cache file of a stream-function wave: a hash of its inputs, of raschii's
    version and of the sources that solve it (see the module docstring)."""
    text = f"{_inputs(height, period, depth, g, order)};{_sources_digest()}"
    return hashlib.sha1(text.encode()).hexdigest()


def _read(path: Path, inputs: str) -> Any:
    """The wave stored in ``path`` for ``inputs``, or ``None`` (missing, damaged, another's)."""
    import numpy as np

    from tetherdyn.waves.nonlinear import FourierWave

    try:
        data = json.loads(path.read_text(encoding="utf-8"))
        if data.get("inputs") != inputs:
            return None
        coef = np.array(data["coefficients"], dtype=np.float64)
        order = int(data["order"])
        if coef.shape != (order + 1, 2):
            return None
        return FourierWave(coefficients=coef, order=order,
                           **{k: float(data[k]) for k in _SCALARS})
    except (OSError, ValueError, TypeError, KeyError, AttributeError):
        return None


def _write(path: Path, inputs: str, wave: Any) -> None:
    """Store ``wave`` in ``path``, whole or not at all (processes may write side by side)."""
    data = {"inputs": inputs, "order": int(wave.order),
            **{k: float(getattr(wave, k)) for k in _SCALARS},
            "coefficients": wave.coefficients.tolist()}
    tmp = path.with_suffix(f".{os.getpid()}.tmp")
    try:
        tmp.write_text(json.dumps(data), encoding="utf-8")  # floats as repr: exact
        os.replace(tmp, path)
    except OSError:
        tmp.unlink(missing_ok=True)


def stream_function(height: float, period: float, depth: float, g: float,
                    order: int | None = None) -> Any:
    """:func:`tetherdyn.waves.nonlinear.stream_function`, solved once per inputs and kept in
    ``<user cache>/tetherdyn/waves`` (see the module docstring).

    Parameters, result and errors as :func:`tetherdyn.waves.nonlinear.stream_function`; the
    result read from the cache is identical to the solve's, bit for bit.
    """
    from tetherdyn.waves import nonlinear

    folder = cache_folder("waves")
    if folder is None:
        return nonlinear.stream_function(height, period, depth, g, order)
    inputs = _inputs(height, period, depth, g, order)
    path = folder / f"{stream_function_key(height, period, depth, g, order)}.json"
    wave = _read(path, inputs)
    if wave is None:
        wave = nonlinear.stream_function(height, period, depth, g, order)
        _write(path, inputs, wave)
    return wave
