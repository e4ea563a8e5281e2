# A generic SI example (not from the thesis): a 3 m discus buoy on a three-leg catenary chain
# mooring, legs 120 degrees apart, in a JONSWAP sea with a sheared current. The environment is
# that of north_sea_jonswap_current.yaml (50 m of water, Hs = 3 m, Tp = 9 s towards 30 deg,
# 1/7 power-law current of 1 m/s towards 60 deg), with a 20 s ramp instead of 30 s so that a
# short run already sees most of the sea.
#
# Every value is ASSUMED, chosen as typical:
# - the hull: a flat vertical cylinder 3 m across and 1.5 m deep (the size of the NDBC 3 m
#   discus), 2500 kg with its mast, instruments and ballast; G 0.6 m above the keel (ballast
#   low, mast high; G must lie below about 1.2 m for the hull to be upright-stable); the moments
#   of inertia of a uniform solid disc; three fairleads on the keel, 1.2 m from the axis,
#   facing the anchors.
# - added mass: the non-dimensional coefficients of the NDBC-type OSU disc (thesis table 4.2,
#   osu_disc_test59.yaml), a disc of similar proportions (a boundary-element computation,
#   added_mass.source: capytaine, would refine them); drag 1.0 along the axis (a flat face) and
#   0.8 across it (a short cylinder).
# - the legs: 120 m of 22 mm studless chain each (mass 19.9 d^2 = 9.63 kg/m, volume-equivalent
#   diameter 1.8 d = 0.0396 m, so 82 N/m submerged; EA = 0.854e11 d^2 = 41.3 MN; drag 2.4 and
#   1.15 on the nominal diameter, i.e. 1.33 and 0.64 on the volume-equivalent one; added mass
#   1.0 and 0.5: the usual studless-chain values, as in MoorPy's line-property formulas), anchored
#   on the seabed 100 m from the buoy at headings 0, 120 and 240 deg. About 80 m of each leg
#   hangs, the rest rests on the seabed; the horizontal pretension is 3.3-4.8 kN a leg (the
#   current loads leg_3 most) and the buoy floats at a draft of about 0.6 m
#   (`tetherdyn statics three_leg_buoy_jonswap_current` shows the lines' static state).
# - the seabed: an elastic foundation 1e4 N/m^2 (chain rests 8 mm deep), Coulomb friction 0.5.
# - the solver: dt 0.2 s (45 steps a peak period), 20 buoy sub-steps, a 10 min sea state, and
#   the legs' time scheme BDF2 (`line_scheme: bdf2`, second order, L-stable) instead of the
#   thesis's Newmark-like relations: with those at alpha = 0.5 (the undamped trapezoidal rule)
#   these chains, resting on the seabed, took up a step-to-step oscillation of their tensions
#   from about 6 s (the foundation mode, omega = sqrt(k/m) ~ 12 rad/s, is not resolved by the
#   step; docs/examples.md); alpha = 0.6 damped it but is first order. Measured with BDF2:
#   20 s, every step converged, at most 3 coupling and 16 line iterations, no events.
# SLACK: in the largest waves the chains go slack at their touchdowns as the fairlead drops at
#   about 1 m/s. The direct integration method cannot integrate a slack line, so those leg
#   steps are taken by the lumped-mass fallback (events line_lumped_step); every coupling step
#   converges. The re-tensioning snaps are not resolved by dt = 0.2 s. Measured over the full
#   600 s (`tetherdyn run three_leg_buoy_jonswap_current`, docs/examples.md): 17 slack
#   episodes, 75 lumped steps, no failed line step, 33.7 minutes on a machine shared with CI.
#   The wave sums are most of that cost: the 200 components go through the local expansion
#   (tetherdyn.waves.local_expansion), 3.9 times faster than summing them at every collocation
#   point over the first 30 s (benchmarks/bench_coupled.py, case 5).
name: three_leg_buoy_jonswap_current
description: >
  3 m discus buoy (2500 kg) on three 120 m chain catenary legs 120 deg apart in 50 m of water,
  JONSWAP Hs = 3 m, Tp = 9 s towards 30 deg, 1/7 power-law current 1 m/s towards 60 deg (SI).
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
    f_min: 0.04 Hz
    f_max: 0.5 Hz
    ramp: 20 s
    stretching: wheeler
  current:
    kind: power_law
    speed: 1.0 m/s             # at the still-water level
    exponent: 0.142857142857   # 1/7
    heading: 60                # deg, direction the current flows towards
  seabed:
    stiffness: 1.0e4           # N/m^2 per m of line: chain rests 8 mm deep (a soft bed; a
                               #   stiffer one needs finer integration where the chain rests)
    damping: 1.0e3             # N s/m^2, dynamics only
    friction: 0.5              # chain on sand/clay (dynamics only; statics is frictionless)

buoy:
  mass: 2500                   # kg
  shape: {kind: cylinder, diameter: 3.0, height: 1.5}
  centre_of_gravity: 0.6       # m above the keel
  inertia:                     # uniform solid disc
    axial: 2812                # kg*m^2, m r^2 / 2
    transverse: 1875           # kg*m^2, m (3 r^2 + h^2) / 12
  attachment_points:           # on the keel, 1.2 m from the axis, towards the anchors
    fairlead_1: [1.2, 0, 0]
    fairlead_2: [-0.6, 1.03923, 0]
    fairlead_3: [-0.6, -1.03923, 0]
  drag_axial: 1.0
  drag_transverse: 0.8
  added_mass:
    source: user               # the OSU disc's coefficients (thesis table 4.2), see above
    C_A11: 2.225
    C_A22: 0.291
    C_A33: 0.291
    C_A26: 0.1887
    C_A66: 0.1434
  hydrostatics: axial
  initial_position: [0, 0, 0.0]     # m, G; draft 0.6 m (the static state is found from
                                    #   here, solver.initial_state: static)
  initial_orientation: {roll: 0, pitch: 0, yaw: 0}

line_types:
  chain_22mm:                  # 22 mm studless chain (see above)
    diameter: 0.0396           # m, volume-equivalent (1.8 d)
    mass_per_length: 9.63      # kg/m (19.9 d^2, d in mm, /1000)
    cdn: 1.33
    cdt: 0.64
    can: 1.0
    cat: 0.5
    law: {kind: elastic, ea: 4.13e7}   # N

lines:
  - name: leg_1
    line_type: chain_22mm
    length: 120                # m
    n_points: 41
    start: {kind: anchor, position: [100, 0, -50]}
    end: {kind: buoy, point: fairlead_1}
  - name: leg_2
    line_type: chain_22mm
    length: 120
    n_points: 41
    start: {kind: anchor, position: [-50, 86.6025, -50]}
    end: {kind: buoy, point: fairlead_2}
  - name: leg_3
    line_type: chain_22mm
    length: 120
    n_points: 41
    start: {kind: anchor, position: [-50, -86.6025, -50]}
    end: {kind: buoy, point: fairlead_3}

solver:
  time_step: 0.2 s
  duration: 600 s
  substeps: 20
  alpha: 0.5                   # not used by the bdf2 legs
  line_scheme: bdf2            # see the note above
  tolerance: 0.001
  max_iterations: 50
  formulation: large_angle

output:
  interval: 0.2 s
