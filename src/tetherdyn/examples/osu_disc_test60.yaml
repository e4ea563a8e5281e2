# OSU wave channel, April 1992, test 60 (DDR2540, table 4.1): disc buoy in regular waves,
# H = 2.5 ft, T = 4.0 s (thesis chapter 4, tables 4.1-4.2, section 4.4, figures 4.8-4.12
# in the thesis's text numbering; docs/validation/thesis-cases.md). US customary units like
# the thesis.
#
# Added mass: the tuned C_A62 = 0.1887, C_A66 = 0.1434 with which the thesis reran tests 60
# and 61 in the large-angle formulation after its parametric study (4.4.2, figure 4.18): its
# final prediction of this test. Its small-angle run (4.4.1) and its first large-angle run used
# table 4.2's C_A62 = -0.579, C_A66 = 1.164: osu_disc_test60_table42.yaml.
#
# The thesis's parametric study (4.4.2, figure 4.18: the pitch error against C_A62 with C_A66
# held) is a sweep of this case over C_A62 (`C_A26` here), C_A66 held at 0.1434:
#   tetherdyn sweep osu_disc_test60 --vary "buoy.added_mass.C_A26=-0.6:1.0:9" -o disc_ca62.nc
# (docs/validation/thesis-cases.md, "The tuned coefficients"; the measured pitch the thesis's
# error needs is not available, so the sweep gives the predicted pitch per value).
#
# Values from the thesis's tables and text carry their source; assumed values (not in the
# thesis, or given only as figures) are marked ASSUMED with the reason.
#
# The hull is modelled as a vertical flat-ended cylinder, 22 in across and 6 in deep (the
# NDBC-type disc of thesis 4.1 has a flat bottom and flat deck). The thesis treated it as an
# oblate spheroid only to compute its added mass (4.2.3); those coefficients are given here
# directly, so the spheroid is not needed. The disc's moment of inertia, centre of gravity and
# tether point were measured (Jenkins et al. 1992) but are not in the thesis. With the ASSUMED
# tether law below the disc floats at a draft of about 0.165 ft (2 in), the tether (strain
# 3.19) pulling about 7.2 lbf: `tetherdyn statics osu_disc_test60` shows it.
#
# The tether: table 4.2 gives 2.42 ft unstretched, section 4.1 "2.41 ft initial mooring length";
# 2.42 ft is used (the table is what the thesis's program read). Table 4.2's diameter is
# smaller than the 5/16 in (0.0260 ft) tube: it matches the tube stretched by a factor
# (0.0260 / 0.013)^2 = 4.0 (an incompressible tube's diameter falls as 1 / sqrt(1 + e)),
# a strain of 3.0, close to the static strain of the ASSUMED law below.
name: osu_disc_test60
description: >
  OSU 1992 wave-channel test 60: 22 in x 6 in disc on a 2.42 ft rubber tether, stream-function
  wave H = 2.5 ft, T = 4.0 s, still-water depth 11.3 ft (thesis table 4.1); tuned added mass.
units: US                      # bare numbers: ft, slug, s, lbf; angles in degrees

environment:
  depth: 11.3                  # ft, still-water depth of the channel (thesis 4.1)
  water_density: 1.99          # slug/ft^3 (table 4.2)
  gravity: 32.2                # ft/s^2 (table 4.2)
  waves:
    kind: stream_function      # thesis 4.2.4: stream-function theory for the regular tests
    height: 2.5                # ft (table 4.1)
    period: 4.0                # s (table 4.1)
    heading: 0                 # deg: waves travel along +x (channel axis)
    ramp: 30 s                 # thesis 4.2.1: 30 s amplitude ramp from rest
    stretching: wheeler        # ASSUMED: the thesis does not say how it took kinematics above SWL
  current:
    kind: none                 # no current in the channel

buoy:
  mass: 0.644                  # slug (table 4.2)
  shape: {kind: cylinder, diameter: 22 in, height: 6 in}   # thesis 4.1; see the note above
  centre_of_gravity: 3 in      # ASSUMED: at mid-depth (a homogeneous hull; measured, not given)
  inertia:                     # ASSUMED: uniform solid disc (measured, not given)
    axial: 0.27                # slug*ft^2, m r^2 / 2
    transverse: 0.149          # slug*ft^2, m (3 r^2 + h^2) / 12
  attachment_points:
    tether: [0, 0, 0]          # ASSUMED: at the keel, on the axis (hull frame: origin at the keel)
  drag_axial: 0.5              # table 4.2 (first value, along the vertical axis x1)
  drag_transverse: 0.5         # table 4.2
  added_mass:
    source: user               # table 4.2 (thesis: oblate-spheroid values, 4.2.3)
    C_A11: 2.225               # axial (heave), table 4.2
    C_A22: 0.291               # transverse, table 4.2
    C_A33: 0.291
    C_A26: 0.1887              # TUNED coupled (thesis 4.4.2, figure 4.18); table 4.2: -0.579
    C_A66: 0.1434              # TUNED rotational coefficient (thesis 4.4.2); table 4.2: 1.164
                               # ASSUMED: the tuned values refer to G (the thesis's centre of
                               #   rotation, 2.2), so reference_z is left at its default, G
  hydrostatics: axial          # thesis: axial immersion plus waterplane moment
  initial_position: [0, 0, 0.085]   # ft, G; ASSUMED draft 0.165 ft (the static state is found
                                    #   from here, solver.initial_state: static)
  initial_orientation: {roll: 0, pitch: 0, yaw: 0}   # deg, upright

line_types:
  rubber_tube:                 # 5/16 in surgical rubber tube (thesis 4.1, table 4.2)
    diameter: 0.013            # ft (table 4.2, disc): the stretched tube (see the
                               #   note at the top); table 4.2's cross-section area, 5.27e-5 ft^2,
                               #   is not used (ASSUMED the rubber wall's, which the tension law
                               #   below already accounts for)
    weight_per_length: 0.00072 # lbf/ft, unit buoyant weight (table 4.2)
    mass_per_length: 2.87e-4   # slug/ft, ASSUMED: w/g + rho pi d^2/4 (the water inside moves
                               #   with the tube)
    cdn: 1.2                   # table 4.2
    cdt: 0.03                  # table 4.2
    can: 1.0                   # table 4.2: C_A
    cat: 0.0                   # ASSUMED: no tangential added mass (the thesis's cable model has
                               #   only the normal one; table 4.2 gives one C_A)
    law:                       # ASSUMED coefficients (thesis fig. 4.2, recalibrated 4.2.5), lbf
      kind: polynomial
      coefficients: [3.15, -0.6, 0.1]   # T = 3.15 e - 0.6 e^2 + 0.1 e^3 lbf; 7.2 lbf at e = 3.19
      max_strain: 5.0          # ASSUMED valid range (surgical tubing stretches to ~6x)

lines:
  - name: tether
    line_type: rubber_tube
    length: 2.42 ft            # unstretched (table 4.2; section 4.1 says 2.41 ft, see the top)
    n_points: 21               # table 4.2: 21 integration points for the disc
    start:
      kind: anchor
      position: [0, 0, -10.3]  # ft: "about 1 ft" above the channel bottom (thesis 4.2.2)
    end:
      kind: buoy
      point: tether

solver:                        # table 4.2 and thesis 4.2.1
  time_step: 0.066 s           # table 4.2: integration step
  duration: 99 s               # table 4.2: 1500 steps (4.2.1: 100 s runs, last 50 s compared)
  substeps: 50                 # table 4.2: 50 small steps for the disc
  alpha: 0.5                   # table 4.2: integration control
  tolerance: 0.001             # table 4.2
  max_iterations: 50           # table 4.2
  formulation: large_angle     # the thesis's tuned rerun was large-angle only (4.4.2)
  force_interpolation: auto    # ASSUMED: tetherdyn's default (`tangent` for this light tether,
                               #   docs/theory/coupling.md); the thesis interpolated the tension
                               #   parabolically through the last three solutions (3.7)
  # n_segments is not given: ASSUMED tetherdyn's multiple shooting, the segments chosen from the
  #   tether's stiffness and the time step; the thesis shot once from end to end (n_segments: 1).
  #   A converged step solves the same discretized problem either way.

output:
  interval: 0.066 s
