# Two-leg, two-point mooring of a large disc buoy (thesis chapter 5, section 5.3, table 5.1 and
# figures 5.1-5.16; /work/shared/MODEL.md section 6, last paragraph). US customary units like the
# thesis. Waves at 45 degrees (thesis figures 5.12-5.16): the mirror symmetry is broken, the
# two legs see the wave with different phases, their horizontal pulls no longer cancel and the
# buoy moves in all six modes, with roll and yaw (thesis 5.3).
# It is two_leg_disc_0deg.yaml with another wave heading (all notes there apply, including
# the legs' BDF2 time scheme and the legs' inertia).
#
# FROM TABLE 5.1: the buoy's mass (25.84 slug) and drag coefficients (0.5, 0.5, 0.5); each leg's
# unstretched length (252 ft), integration points (41), unit buoyant weight (6.856 lb/ft),
# diameter (0.375 ft; area 0.11 ft^2), tangential and normal drag (0.02, 1.2) and added-mass
# (1.0) coefficients; the fluid (1.99 slug/ft^3, 32.2 ft/s^2), the time step (0.5 s), 200 steps
# (100 s), 50 sub-steps, integration control 0.5, tolerance 0.001 and at most 50 iterations.
#
# ASSUMED (the thesis gives none of these; figure 5.1, the layout, survives only as a caption):
# - water depth 100 ft and the layout: the legs in the vertical y-z plane, anchored on the seabed
#   200 ft either side of the buoy, hanging as catenaries with their lower part resting on the
#   seabed (a leg of 6.856 lb/ft cannot hang free from a buoy of this size: both fully suspended
#   would pull down 3456 lbf). With these values about 140 ft of each leg is suspended, the
#   horizontal tension is about 290 lbf and the buoy floats at a draft of about 0.86 ft;
#   `tetherdyn statics two_leg_disc_45deg` shows the static state.
# - the hull: a flat vertical cylinder 8 ft across and 2 ft deep (a "large disc"), G at
#   mid-depth, the moments of inertia of a uniform solid disc, and the fairleads on the keel,
#   3.5 ft either side of the axis, facing the anchors.
# - added mass: the thesis computed it (KBLDYN94, oblate-spheroid formulas, 4.2.3, zero frequency
#   since the waves are long); here the non-dimensional coefficients of the NDBC-type OSU disc
#   are used: table 4.2's C_A11, C_A22, C_A33 (those formulas' values for a disc of similar
#   proportions) and the coupled and rotational C_A62 = 0.1887, C_A66 = 0.1434 the thesis
#   tuned for that disc (4.4.2, osu_disc_test60.yaml), not table 4.2's -0.579, 1.164.
# - the legs' axial stiffness EA = 1.0e6 lbf (table 5.1 gives no tension-strain law): the static
#   strain is then ~0.1 %, so the legs behave as nearly inextensible catenaries. Their mass per
#   length is the buoyant weight plus the displaced water, w/g + rho pi d^2/4.
# - the seabed: a soft elastic foundation, 100 lbf/ft^2 (a leg rests 0.07 ft deep: a stiffer bed
#   needs finer integration where the leg rests), no friction.
# - the wave: regular Airy wave H = 4 ft, T = 8 s (table 5.1 gives no wave; the thesis only says
#   its length is long enough for zero-frequency added mass: here 316 ft, 40 buoy diameters),
#   with the thesis's 30 s ramp from rest (4.2.1).
#
name: two_leg_disc_45deg
description: >
  Thesis chapter 5 two-leg, two-point mooring: 8 ft x 2 ft disc buoy (25.84 slug) on two 252 ft
  catenary legs (6.856 lb/ft) in 100 ft of water, Airy wave H = 4 ft, T = 8 s from 45 deg
  (oblique: roll and yaw).
units: US                      # bare numbers: ft, slug, s, lbf; angles in degrees

environment:
  depth: 100                   # ft (ASSUMED)
  water_density: 1.99          # slug/ft^3 (table 5.1)
  gravity: 32.2                # ft/s^2 (table 5.1)
  waves:
    kind: airy                 # ASSUMED: regular linear wave (table 5.1 gives none)
    height: 4.0                # ft (ASSUMED)
    period: 8.0                # s (ASSUMED): length 316 ft in 100 ft of water
    heading: 45                # deg: oblique to the legs' plane
    ramp: 30 s                 # thesis 4.2.1: 30 s amplitude ramp from rest
    stretching: wheeler        # ASSUMED
  current:
    kind: none
  seabed:
    stiffness: 100             # lbf/ft^2 per ft of line (ASSUMED): a leg rests 0.07 ft deep
    damping: 100               # lbf s/ft^2 (ASSUMED), dynamics only
    friction: 0.0              # ASSUMED: no seabed friction

buoy:
  mass: 25.84                  # slug (table 5.1)
  shape: {kind: cylinder, diameter: 8 ft, height: 2 ft}   # ASSUMED (see the note above)
  centre_of_gravity: 1.0       # ft above the keel. ASSUMED: at mid-depth (a homogeneous hull)
  inertia:                     # ASSUMED: uniform solid disc
    axial: 206.7               # slug*ft^2, m r^2 / 2
    transverse: 112.0          # slug*ft^2, m (3 r^2 + h^2) / 12
  attachment_points:           # ASSUMED: on the keel, 3.5 ft from the axis, towards the anchors
    fairlead_1: [0, 3.5, 0]
    fairlead_2: [0, -3.5, 0]
  drag_axial: 0.5              # table 5.1
  drag_transverse: 0.5         # table 5.1
  added_mass:
    source: user               # ASSUMED: the OSU disc's coefficients, see the note above
    C_A11: 2.225               # axial (heave)
    C_A22: 0.291               # transverse
    C_A33: 0.291
    C_A26: 0.1887              # coupled (thesis's C_A62): the OSU disc's TUNED value (4.4.2),
    C_A66: 0.1434              #   not table 4.2's -0.579, 1.164; rotational, likewise
  hydrostatics: axial          # thesis: axial immersion plus waterplane moment
  initial_position: [0, 0, 0.14]   # ft, G; ASSUMED draft 0.86 ft (the static state is found
                                   #   from here, solver.initial_state: static)
  initial_orientation: {roll: 0, pitch: 0, yaw: 0}   # deg, upright

line_types:
  leg:                         # table 5.1
    diameter: 0.375            # ft (area 0.11 ft^2)
    weight_per_length: 6.856   # lbf/ft, unit buoyant weight
    mass_per_length: 0.4327    # slug/ft, ASSUMED: w/g + rho pi d^2/4 = 0.2129 + 0.2198
    cdn: 1.2                   # table 5.1
    cdt: 0.02                  # table 5.1
    can: 1.0                   # table 5.1: C_A
    cat: 0.0                   # ASSUMED: no tangential added mass (the thesis's cable model has
                               #   only the normal one; table 5.1 gives one C_A)
    law: {kind: elastic, ea: 1.0e6}   # lbf (ASSUMED, see above)

lines:
  - name: leg_1
    line_type: leg
    length: 252                # ft, unstretched (table 5.1)
    n_points: 41               # table 5.1
    start:
      kind: anchor
      position: [0, 200, -100]   # ft, on the seabed (ASSUMED)
    end:
      kind: buoy
      point: fairlead_1
  - name: leg_2
    line_type: leg
    length: 252
    n_points: 41
    start:
      kind: anchor
      position: [0, -200, -100]  # ft: the mirror image of leg_1
    end:
      kind: buoy
      point: fairlead_2

solver:                        # table 5.1
  time_step: 0.5 s
  duration: 100 s              # 200 steps (table 5.1)
  substeps: 50
  alpha: 0.5                   # table 5.1 (not used by the bdf2 legs)
  line_scheme: bdf2            # NOT the thesis's: see the note at the top
  tolerance: 0.001
  max_iterations: 50
  formulation: large_angle     # thesis chapter 5 extends the large-angle algorithm
  # force_interpolation: not given, `auto`: `consistent` here (see the note at the top), an
  #   ASSUMED departure from the thesis's parabolic interpolation (3.7).
  # n_segments is not given: ASSUMED tetherdyn's multiple shooting, the segments chosen from
  #   the legs' stiffness and the time step; the thesis shot once from end to end.

output:
  interval: 0.5 s
