"""Physical constants and defaults [SI]. Leaf module."""

#: Standard gravitational acceleration [m/s^2].
G_STANDARD: float = 9.80665
#: Default gravitational acceleration used by offshore codes (MoorDyn, MoorPy) [m/s^2].
G_DEFAULT: float = 9.81
#: Default sea-water density [kg/m^3].
RHO_SEAWATER: float = 1025.0
#: Fresh-water density [kg/m^3].
RHO_FRESHWATER: float = 1000.0
#: Density of air [kg/m^3] (wind loads).
RHO_AIR: float = 1.225
