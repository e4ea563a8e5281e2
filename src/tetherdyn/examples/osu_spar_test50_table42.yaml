# OSU wave channel, April 1992, test 50 (DCR3530, table 4.1): spar buoy in regular waves,
# H = 3.5 ft, T = 3.0 s (thesis chapter 4, tables 4.1-4.2, section 4.6, figures 4.45-4.49
# in the thesis's text numbering; docs/validation/thesis-cases.md). US customary units like
# the thesis.
#
# Added mass: table 4.2's C_A62 = -0.579, C_A66 = 0.904, with which the thesis made its
# small-angle run (4.6.1) and its first large-angle run (4.6.2) of this test, before rerunning
# it with the tuned coefficients of its parametric study (osu_spar_test50.yaml).
#
# Values from the thesis's tables and text carry their source; assumed values (not in the
# thesis, or given only as figures) are marked ASSUMED with the reason.
#
# The spar's moment of inertia, centre of gravity and tether point were measured (Jenkins et al.
# 1992) but are not in the thesis. With the ASSUMED tether law below the spar floats at a draft
# of about 3.52 ft (42 in of its 50 in), where the tether's pull (about 4.3 lbf at a strain of
# 1.80) balances the excess buoyancy: `tetherdyn statics osu_spar_test50_table42` shows it.
#
# The tether: table 4.2 gives 2.42 ft unstretched, section 4.1 "2.41 ft initial mooring length";
# 2.42 ft is used (the table is what the thesis's program read). Table 4.2's diameter is
# smaller than the 5/16 in (0.0260 ft) tube: it matches the tube stretched by a factor
# (0.0260 / 0.015)^2 = 3.0 (an incompressible tube's diameter falls as 1 / sqrt(1 + e)),
# a strain of 2.0, close to the static strain of the ASSUMED law below.
name: osu_spar_test50_table42
description: >
  OSU 1992 wave-channel test 50: 6.35 in x 50 in spar on a 2.42 ft rubber tether, stream-function
  wave H = 3.5 ft, T = 3.0 s, still-water depth 11.3 ft (thesis table 4.1); table 4.2 added mass.
units: US                      # bare numbers: ft, slug, s, lbf; angles in degrees

environment:
  depth: 11.3                  # ft, still-water depth of the channel (thesis 4.1)
  water_density: 1.99          # slug/ft^3 (table 4.2)
  gravity: 32.2                # ft/s^2 (table 4.2)
  waves:
    kind: stream_function      # thesis 4.2.4: stream-function theory for the regular tests
    height: 3.5                # ft (table 4.1)
    period: 3.0                # s (table 4.1)
    heading: 0                 # deg: waves travel along +x (channel axis)
    ramp: 30 s                 # thesis 4.2.1: 30 s amplitude ramp from rest
    stretching: wheeler        # ASSUMED: the thesis does not say how it took kinematics above SWL
  current:
    kind: none                 # no current in the channel

buoy:
  mass: 1.407                  # slug (table 4.2)
  shape: {kind: cylinder, diameter: 6.35 in, height: 50 in}   # thesis 4.1: plastic cylinder
  centre_of_gravity: 1.5       # ft above the keel. ASSUMED: ballasted low (the hull takes
                               #   ballast, thesis 4.1); G must lie below about 1.9 ft for the
                               #   spar to be upright-stable at its draft
  inertia:                     # ASSUMED: uniform solid cylinder (about its middle)
    axial: 0.049               # slug*ft^2, m r^2 / 2
    transverse: 2.0            # slug*ft^2, m (3 r^2 + L^2) / 12 = 2.06, rounded
  attachment_points:
    tether: [0, 0, 0]          # ASSUMED: at the keel, on the axis (hull frame: origin at the keel)
  drag_axial: 1.0              # table 4.2 (first value, along the vertical axis x1)
  drag_transverse: 0.35        # table 4.2
  added_mass:
    source: user               # table 4.2 (thesis: prolate-spheroid values, 4.2.3)
    C_A11: 0.039               # axial (heave), table 4.2
    C_A22: 0.939               # transverse, table 4.2
    C_A33: 0.939
    C_A26: -0.579              # coupled (thesis's C_A62), table 4.2 "(Ca66 Ca26)": 0.904 -0.579
    C_A66: 0.904               # rotational, table 4.2
                               # ASSUMED: table 4.2's values refer to G (thesis 4.2.3: "transformed
                               #   to the center of gravity"), so reference_z is left at G
  hydrostatics: axial          # thesis: axial immersion plus waterplane moment
  initial_position: [0, 0, -2.02]   # ft, G; ASSUMED draft 3.52 ft (the static state is found
                                    #   from here, solver.initial_state: static)
  initial_orientation: {roll: 0, pitch: 0, yaw: 0}   # deg, upright

line_types:
  rubber_tube:                 # 5/16 in surgical rubber tube (thesis 4.1, table 4.2)
    diameter: 0.015            # ft (table 4.2, spar): the stretched tube (see the
                               #   note at the top); table 4.2's cross-section area, 6.57e-5 ft^2,
                               #   is not used (ASSUMED the rubber wall's, which the tension law
                               #   below already accounts for)
    weight_per_length: 0.00072 # lbf/ft, unit buoyant weight (table 4.2)
    mass_per_length: 3.74e-4   # slug/ft, ASSUMED: w/g + rho pi d^2/4 (the water inside moves
                               #   with the tube)
    cdn: 1.2                   # table 4.2
    cdt: 0.03                  # table 4.2
    can: 1.0                   # table 4.2: C_A
    cat: 0.0                   # ASSUMED: no tangential added mass (the thesis's cable model has
                               #   only the normal one; table 4.2 gives one C_A)
    law:                       # ASSUMED coefficients (thesis fig. 4.2, recalibrated 4.2.5), lbf
      kind: polynomial
      coefficients: [3.15, -0.6, 0.1]   # T = 3.15 e - 0.6 e^2 + 0.1 e^3 lbf; 4.3 lbf at e = 1.80
      max_strain: 5.0          # ASSUMED valid range (surgical tubing stretches to ~6x)

lines:
  - name: tether
    line_type: rubber_tube
    length: 2.42 ft            # unstretched (table 4.2; section 4.1 says 2.41 ft, see the top)
    n_points: 21               # table 4.2: 21 integration points for the spar
    start:
      kind: anchor
      position: [0, 0, -10.3]  # ft: "about 1 ft" above the channel bottom (thesis 4.2.2)
    end:
      kind: buoy
      point: tether

solver:                        # table 4.2 and thesis 4.2.1
  time_step: 0.066 s           # table 4.2: integration step
  duration: 99 s               # table 4.2: 1500 steps (4.2.1: 100 s runs, last 50 s compared)
  substeps: 20                 # table 4.2: 20 small steps for the spar
  alpha: 0.5                   # table 4.2: integration control
  tolerance: 0.001             # table 4.2
  max_iterations: 50           # table 4.2
  formulation: large_angle     # thesis 4.6.2 (KBLDYN94); small_angle for its KBLDYNML runs (4.6.1)
  force_interpolation: auto    # ASSUMED: tetherdyn's default (`tangent` for this light tether,
                               #   docs/theory/coupling.md); the thesis interpolated the tension
                               #   parabolically through the last three solutions (3.7)
  # n_segments is not given: ASSUMED tetherdyn's multiple shooting, the segments chosen from the
  #   tether's stiffness and the time step; the thesis shot once from end to end (n_segments: 1).
  #   A converged step solves the same discretized problem either way.

output:
  interval: 0.066 s
