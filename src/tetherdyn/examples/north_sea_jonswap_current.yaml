# A generic SI example (not from the thesis): the sea at a site in 50 m of water, a JONSWAP sea
# with a sheared tidal current. All values are ASSUMED, chosen as typical of a moderate North
# Sea state. It describes the environment only (no buoy or lines): see chain_catenary.yaml for a
# mooring line and osu_sphere_test5.yaml for a tethered buoy.
name: north_sea_jonswap_current
description: >
  50 m water depth, JONSWAP Hs = 3 m, Tp = 9 s travelling towards 30 deg, 1/7 power-law
  current of 1 m/s at the surface flowing towards 60 deg.
units: SI

environment:
  depth: 50                    # m
  water_density: 1025 kg/m^3   # sea water
  gravity: 9.81                # m/s^2
  waves:
    kind: jonswap
    hs: 3.0                    # m
    tp: 9.0                    # s
    gamma: 3.3                 # mean JONSWAP
    heading: 30                # deg, direction of travel, counter-clockwise from +x
    seed: 2024                 # fixed: reproducible sea
    n_components: 200
    f_min: 0.04 Hz             # band of the components (default would be chosen from tp)
    f_max: 0.5 Hz
    ramp: 30 s
    stretching: wheeler
    # spreading: {s: 10, n_directions: 9}   # short-crested alternative
  current:
    kind: power_law
    speed: 1.0 m/s             # at the still-water level
    exponent: 0.142857142857   # 1/7
    heading: 60                # deg, direction the current flows towards
