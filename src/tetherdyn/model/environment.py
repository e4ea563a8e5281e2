"""The ``environment:`` section of a case file: depth, fluid, waves and current.

Every quantity is converted to SI when the section is validated (see
:mod:`tetherdyn.model.units`); headings are stored in radians, frequencies in Hz.
:func:`tetherdyn.model.compile.compile_environment` turns a validated :class:`EnvironmentSpec`
into the physics object :class:`tetherdyn.waves.environment.Environment`.

Conventions (``docs/conventions.md``): z up from the still-water level, seabed at ``z = -depth``;
a heading is the direction the waves (or the current) travel *towards*, counter-clockwise from
+x seen from above, in degrees in the file.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import Field, PrivateAttr, ValidationInfo, field_validator, model_validator
from pydantic_core import PydanticCustomError

from tetherdyn.constants import G_DEFAULT, RHO_SEAWATER
from tetherdyn.model.spec import NonNegativeInt, PositiveInt, Spec
from tetherdyn.model.units import (
    LENGTH,
    TIME,
    Acceleration,
    Angle,
    Density,
    Dimensionless,
    FoundationDamping,
    FoundationStiffness,
    Frequency,
    Heading,
    Length,
    NonNegative,
    Positive,
    Range,
    Time,
    Velocity,
    bounded,
    to_si,
    ureg,
)

StretchingName = Literal["wheeler", "extrapolation", "none"]

_HEADING_DOC = ("Direction the waves travel towards, counter-clockwise from +x seen from above "
                "(a bare number is in degrees).")


class _WaveBase(Spec):
    heading: Heading = Field(0.0, description=_HEADING_DOC)
    ramp: NonNegative[Time] = Field(
        0.0, description="Duration of the half-cosine amplitude ramp from rest (the thesis used "
                         "30 s); 0 = no ramp.")
    stretching: StretchingName = Field(
        "wheeler", description="Kinematics above the still-water level: Wheeler stretching, "
                               "linear extrapolation, or none (kinematics of z = 0 above it).")


class NoWaves(Spec):
    """Still water."""

    kind: Literal["none"] = "none"


class AiryWaves(_WaveBase):
    """Regular linear (Airy) wave in finite depth."""

    kind: Literal["airy"]
    height: Positive[Length] = Field(description="Wave height, crest to trough.")
    period: Positive[Time] = Field(description="Wave period.")
    phase: bounded(Angle, Range(ge=-2 * math.pi, le=2 * math.pi,  # type: ignore[valid-type]
                                text="must be between -360 deg and 360 deg")) = Field(
        0.0, description="Phase of the elevation cosine at x = y = t = 0 (bare number: degrees).")


class StreamFunctionWaves(_WaveBase):
    """Regular nonlinear wave by Fenton's stream-function method (used for the thesis cases).

    The height must be at most the breaking limit :func:`breaking_height` (checked with the
    depth, by :class:`EnvironmentSpec`).
    """

    kind: Literal["stream_function"]
    height: Positive[Length] = Field(description="Wave height, crest to trough.")
    period: Positive[Time] = Field(description="Wave period.")
    order: Annotated[PositiveInt, Field(le=50)] | None = Field(
        None, description="Number of Fourier terms N (default: chosen by the wave model).")


class Stokes5Waves(_WaveBase):
    """Regular fifth-order Stokes wave."""

    kind: Literal["stokes5"]
    height: Positive[Length] = Field(description="Wave height, crest to trough.")
    period: Positive[Time] = Field(description="Wave period.")


class Spreading(Spec):
    """Directional spreading cos^(2s)((theta - heading)/2) about the mean heading."""

    s: bounded(Dimensionless, Range(gt=0.0, le=100.0)) = Field(  # type: ignore[valid-type]
        description="Spreading exponent s of the cos-2s distribution.")
    n_directions: Annotated[PositiveInt, Field(le=361)] = Field(
        9, description="Number of discrete directions.")


class _SpectralBase(_WaveBase):
    hs: Positive[Length] = Field(description="Significant wave height Hm0.")
    tp: Positive[Time] = Field(description="Peak period.")
    seed: NonNegativeInt = Field(0, description="Seed of the random phases (reproducible sea).")
    n_components: Annotated[PositiveInt, Field(le=100_000)] = Field(
        200, description="Number of frequency components.")
    f_min: Positive[Frequency] | None = Field(
        None, description="Lowest component frequency [Hz] (default: chosen from tp).")
    f_max: Positive[Frequency] | None = Field(
        None, description="Highest component frequency [Hz] (default: chosen from tp).")
    spreading: Spreading | None = Field(None, description="Directional spreading (default: "
                                                          "long-crested).")

    @model_validator(mode="after")
    def _band(self) -> _SpectralBase:
        if self.f_min is not None and self.f_max is not None and not self.f_min < self.f_max:
            raise PydanticCustomError(
                "cross_field", "{msg}",
                {"path": "f_max", "msg": f"f_max ({self.f_max:g} Hz) must be > f_min "
                                         f"({self.f_min:g} Hz)"})
        return self


class JonswapSea(_SpectralBase):
    """Irregular sea from a JONSWAP spectrum."""

    kind: Literal["jonswap"]
    gamma: bounded(Dimensionless, Range(ge=1.0, le=10.0)) = Field(  # type: ignore[valid-type]
        3.3, description="Peak enhancement factor (3.3 = mean JONSWAP).")


class PiersonMoskowitzSea(_SpectralBase):
    """Irregular sea from a Pierson-Moskowitz spectrum (JONSWAP with gamma = 1)."""

    kind: Literal["pierson_moskowitz"]


def _unit_of(unit: str, dim_si: str, what: str) -> str:
    import pint

    try:
        ureg().Quantity(1.0, unit).to(dim_si)
    except (pint.PintError, AssertionError, ValueError, TypeError, AttributeError, SyntaxError):
        raise PydanticCustomError("unit_dimension", "not a unit of {what} (e.g. {ex})",
                                  {"what": what, "ex": "'s'" if what == "time" else "'m', 'ft'"}
                                  ) from None
    return unit


class RecordUnits(Spec):
    """Units of the columns of a recorded elevation file."""

    time: str = Field("s", description="Unit of the time column.")
    elevation: str | None = Field(
        None, description="Unit of the elevation column (default: m under SI, ft under US).")

    @field_validator("time")
    @classmethod
    def _time(cls, v: str) -> str:
        return _unit_of(v, "s", "time")

    @field_validator("elevation", mode="after")
    @classmethod
    def _elev(cls, v: str | None) -> str | None:
        return None if v is None else _unit_of(v, "m", "length")

    def factors(self, system: str) -> tuple[float, float]:
        """SI factors ``(time, elevation)`` by which the columns are multiplied."""
        el = self.elevation or LENGTH.bare_unit(system)
        return (to_si(f"1 {self.time}", TIME, system), to_si(f"1 {el}", LENGTH, system))


class RecordedSea(_WaveBase):
    """Irregular sea reconstructed by FFT from a measured surface-elevation record (CSV)."""

    kind: Literal["record"]
    file: str = Field(description="CSV file with a header row, path relative to the case file.")
    time_column: str = Field("time", description="Name of the time column.")
    elevation_column: str = Field("elevation", description="Name of the elevation column.")
    units: RecordUnits = Field(default_factory=lambda: RecordUnits.model_validate({}),
                               description="Units of the record's columns.")
    f_max: Positive[Frequency] | None = Field(
        None, description="Components above this frequency [Hz] are dropped.")
    #: The unit system of the case, captured at validation (bare units of the record).
    _system: str = PrivateAttr("SI")

    @field_validator("file")
    @classmethod
    def _exists(cls, v: str, info: ValidationInfo) -> str:
        path = resolve_path(v, info.context)
        if not file_exists(path):
            raise PydanticCustomError("file_missing", "file not found: {path}",
                                      {"path": str(path)})
        return v

    @model_validator(mode="after")
    def _capture_system(self, info: ValidationInfo) -> RecordedSea:
        ctx = info.context if isinstance(info.context, dict) else {}
        self._system = str(ctx.get("units", "SI"))
        return self

    @property
    def system(self) -> str:
        """Unit system of the case the record belongs to (meaning of default units)."""
        return self._system

    def path(self, base_dir: str | Path | None) -> Path:
        """Absolute path of the record file."""
        return resolve_path(self.file, {"base_dir": base_dir})


def file_exists(path: Path) -> bool:
    """Whether ``path`` is a file; where the system refuses to look (a name longer than it
    allows, a component that is not a folder), a ``file_read`` error with its reason, so that
    the case's field reports it instead of a traceback."""
    try:
        return path.is_file()
    except OSError as exc:
        raise PydanticCustomError("file_read", "cannot read {path}: {why}",
                                  {"path": str(path), "why": exc.strerror or str(exc)}) from None


def resolve_path(file: str, context: Any) -> Path:
    """``file`` relative to ``context["base_dir"]`` (the case file's folder) unless absolute."""
    p = Path(file).expanduser()
    base = context.get("base_dir") if isinstance(context, dict) else None
    if not p.is_absolute() and base is not None:
        p = Path(base) / p
    return p.resolve()


WaveSpec = Annotated[
    NoWaves | AiryWaves | StreamFunctionWaves | Stokes5Waves | JonswapSea | PiersonMoskowitzSea
    | RecordedSea,
    Field(discriminator="kind"),
]
WAVE_KINDS: tuple[str, ...] = ("none", "airy", "stream_function", "stokes5", "jonswap",
                               "pierson_moskowitz", "record")


class _CurrentBase(Spec):
    heading: Heading = Field(0.0, description="Direction the current flows towards, "
                                              "counter-clockwise from +x (bare number: degrees).")


class NoCurrent(Spec):
    """No current."""

    kind: Literal["none"] = "none"


class UniformCurrent(_CurrentBase):
    """The same speed at every depth."""

    kind: Literal["uniform"]
    speed: NonNegative[Velocity] = Field(description="Current speed.")


class PowerLawCurrent(_CurrentBase):
    """Speed ``speed * ((z + depth)/depth)**exponent``: ``speed`` at the surface, 0 at seabed."""

    kind: Literal["power_law"]
    speed: NonNegative[Velocity] = Field(description="Current speed at the still-water level.")
    exponent: bounded(Dimensionless, Range(gt=0.0, le=1.0)) = Field(  # type: ignore[valid-type]
        1.0 / 7.0, description="Power-law exponent (1/7 is the classic tidal profile).")


class PiecewiseLinearCurrent(_CurrentBase):
    """Speed interpolated linearly between given depths (constant beyond the end points)."""

    kind: Literal["piecewise_linear"]
    profile: list[tuple[Length, Velocity]] = Field(
        min_length=2, description="List of [z, speed] pairs, z up from the still-water level "
                                  "(z <= 0), in increasing or decreasing order of z.")

    @field_validator("profile")
    @classmethod
    def _sorted(cls, v: list[tuple[float, float]]) -> list[tuple[float, float]]:
        z = [p[0] for p in v]
        up = all(b > a for a, b in zip(z, z[1:], strict=False))
        down = all(b < a for a, b in zip(z, z[1:], strict=False))
        if not (up or down):
            raise PydanticCustomError(
                "not_sorted", "z must be strictly increasing or strictly decreasing "
                              "(no repeated depths)", {})
        return sorted(v)


CurrentSpec = Annotated[
    NoCurrent | UniformCurrent | PowerLawCurrent | PiecewiseLinearCurrent,
    Field(discriminator="kind"),
]
CURRENT_KINDS: tuple[str, ...] = ("none", "uniform", "power_law", "piecewise_linear")


class SeabedSpec(Spec):
    """Seabed contact of the lines: an elastic foundation under a plane seabed at ``z = -depth``.

    The plane may slope about y (``z_b(x) = -depth + x tan(slope)``, rising towards +x for a
    positive slope). Where a line point penetrates the seabed by ``p`` it feels, per unit
    unstretched length, ``stiffness * p - damping * v_n`` normal to the seabed (never pulling)
    and, in dynamics, Coulomb friction ``friction * N`` regularized below
    ``friction_velocity``. Statics is frictionless (Irvine's C_B = 0).
    """

    stiffness: Positive[FoundationStiffness] = Field(
        description="Foundation stiffness per unit unstretched length of line (N/m per m of "
                    "penetration); MoorDyn's kBot times the line diameter (its default, "
                    "3e6 Pa/m, is 2.7e5 N/m/m for a 0.09 m chain).")
    damping: NonNegative[FoundationDamping] = Field(
        0.0, description="Foundation damping per unit length (dynamics only). It ramps in "
        "smoothly over the line's resting penetration w/k, so the force and its slope are "
        "continuous where a moving point reaches the seabed.")
    friction: bounded(Dimensionless, Range(ge=0.0, le=10.0)) = Field(  # type: ignore[valid-type]
        0.0, description="Coulomb friction coefficient (dynamics only; statics is frictionless).")
    friction_velocity: Positive[Velocity] = Field(
        0.01, description="Velocity below which friction is regularized (tanh).")
    slope: bounded(Angle, Range(gt=-0.5 * math.pi, lt=0.5 * math.pi,  # type: ignore[valid-type]
                                text="must be between -90 deg and 90 deg (exclusive)")) = Field(
        0.0, description="Slope of the seabed about y (bare number: degrees); positive rises "
                         "towards +x.")
    contact: Literal["auto", "nodal", "distributed"] = Field(
        "auto", description="Where the lines feel the seabed: 'nodal' lumps each substep "
        "node's share of the foundation at the node (as lumped-mass codes do) and carries the "
        "weight between grounded nodes by a distributed support, so cost and robustness do not "
        "depend on the stiffness (no friction yet); 'distributed' puts the foundation in the "
        "cable equations, whose boundary layers of width sqrt(T/k) are then resolved by "
        "substeps (costly on a stiff bed); 'auto': nodal without friction, distributed with it "
        "(docs/theory/cable.md section 13).")

    def z_at(self, x: float, depth: float) -> float:
        """Seabed height at horizontal position ``x`` [m] for water depth ``depth`` [m]."""
        return -depth + x * math.tan(self.slope)


def breaking_height(period: float, depth: float, g: float) -> tuple[float, float]:
    """The breaking limit of a stream-function wave of ``period`` [s] in ``depth`` [m]:
    ``(H_max, L)`` [m].

    H_max is the height of the highest steady wave of length L (Williams 1981, the Fenton 1990
    rational fit :func:`tetherdyn.waves.nonlinear.max_wave_height`: H/h = 0.141063 L/h + ...,
    H/L -> 0.1412 in deep water), with L the linear (Airy) wave length of the period. It agrees
    with Miche's H/L = 0.142 tanh(kd) within 1 % in deep water; in shallow water Miche's form
    is higher (10 % at kd = 0.68), Williams's computed waves are not. The wave's own length
    is longer than the linear one (by up to 9 % for the highest wave in deep water), so the
    true limit at this period is a little higher; but the stream-function solution starts from
    the linear length, where a higher wave is beyond breaking, and fails. Up to this bound it
    converges: waves at 85 % of it (kd = 0.67, 0.68, 1.66, 3.16 and 11.2, depths 1-100 m)
    and at 97-99 % (kd = 0.68, 1.66, 11.2) were solved.

    J. M. Williams, "Limiting gravity waves in water of finite depth", Phil. Trans. R. Soc. A
    302 (1981) 139-188; J. D. Fenton, "Nonlinear wave theories", The Sea vol. 9 (1990) 3-25.
    """
    from tetherdyn.waves.dispersion import wave_length
    from tetherdyn.waves.nonlinear import max_wave_height

    with np.errstate(all="ignore"):  # an extreme period gives no finite length: nan, no limit
        length = float(wave_length(period, depth, g))
        return float(max_wave_height(length, depth)), length


class EnvironmentSpec(Spec):
    """Water depth, fluid properties, waves and current."""

    depth: Positive[Length] = Field(description="Still-water depth (seabed at z = -depth).")
    water_density: Positive[Density] = Field(RHO_SEAWATER, description="Water density "
                                             "(default 1025 kg/m^3).")
    gravity: Positive[Acceleration] = Field(G_DEFAULT, description="Gravitational acceleration "
                                            "(default 9.81 m/s^2).")
    waves: WaveSpec = Field(default_factory=NoWaves, description="Wave field, by `kind`.")
    current: CurrentSpec = Field(default_factory=NoCurrent, description="Current, by `kind`.")
    seabed: SeabedSpec | None = Field(
        None, description="Seabed contact of the lines (elastic foundation). Default: none -- "
                          "lines pass through z = -depth unresisted, which is right for lines "
                          "that never reach the bottom (the OSU tethers); give it for lines "
                          "that rest on the seabed (catenary moorings).")

    @model_validator(mode="after")
    def _below_breaking(self) -> EnvironmentSpec:
        waves = self.waves
        if isinstance(waves, StreamFunctionWaves):
            try:
                hmax, length = breaking_height(waves.period, self.depth, self.gravity)
            except (ArithmeticError, ValueError):  # no finite wave length: the physics decides
                return self
            if waves.height > hmax:
                kd = 2.0 * math.pi * self.depth / length
                raise PydanticCustomError(
                    "cross_field", "{msg}",
                    {"path": "waves.height",
                     "msg": f"{waves.height:g} (SI): a height at most the breaking limit "
                            f"H_max = {hmax:.4g} m of a {waves.period:g} s wave in "
                            f"{self.depth:g} m of water (Williams 1981, Fenton 1990 fit, at "
                            f"the linear wave length L = {length:.4g} m, kd = {kd:.3g}; "
                            f"H/H_max = {waves.height / hmax:.3g})"})
        return self

    @model_validator(mode="after")
    def _profile_in_water(self) -> EnvironmentSpec:
        cur = self.current
        if isinstance(cur, PiecewiseLinearCurrent):
            for z, _ in cur.profile:
                if z > 1e-12 or z < -self.depth * (1.0 + 1e-12):
                    raise PydanticCustomError(
                        "cross_field", "{msg}",
                        {"path": "current.profile",
                         "msg": f"z = {z:g} m is outside the water column "
                                f"[-{self.depth:g} m, 0]"})
        return self
