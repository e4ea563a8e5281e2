# OSU wave channel, April 1992, test 70 (DSR1520, table 4.1): sphere buoy in regular waves,
# H = 1.5 ft, T = 2.0 s (thesis chapter 4, tables 4.1-4.2, section 4.5, figures 4.19-4.23
# in the thesis's text numbering; docs/validation/thesis-cases.md). US customary units like
# the thesis.
#
# Added mass: the coefficients the thesis's program computed for the sphere (table 4.2), in
# both formulations (4.5.1, 4.5.2); the tuned C_A62 = -0.5, C_A66 = 0.044 were used only for
# tests 5 and 6 (osu_sphere_test5.yaml).
#
# Values from the thesis's tables and text carry their source; assumed values (not in the
# thesis, or given only as figures) are marked ASSUMED with the reason.
#
# The buoy's moment of inertia, centre of gravity and tether point were measured (Jenkins et al.
# 1992) but are not in the thesis; the tether's tension-strain polynomial is shown only as a
# figure (thesis fig. 4.2) and was then recalibrated to the measured initial tension and draft
# (thesis 4.2.5). Here the polynomial is chosen so that the tether, stretched from an anchor
# 1 ft above the bottom to the keel of the half-immersed sphere, carries the sphere's net
# buoyancy (6.79 lbf): `tetherdyn statics osu_sphere_test70` shows it.
#
# The tether: table 4.2 gives 2.42 ft unstretched, section 4.1 "2.41 ft initial mooring length";
# 2.42 ft is used (the table is what the thesis's program read). Table 4.2's diameter is
# smaller than the 5/16 in (0.0260 ft) tube: it matches the tube stretched by a factor
# (0.0260 / 0.013)^2 = 4.0 (an incompressible tube's diameter falls as 1 / sqrt(1 + e)),
# a strain of 3.0, close to the static strain of the ASSUMED law below.
name: osu_sphere_test70
description: >
  OSU 1992 wave-channel test 70: 13.5 in sphere on a 2.42 ft rubber tether, stream-function
  wave H = 1.5 ft, T = 2.0 s, still-water depth 11.3 ft (thesis table 4.1); computed added mass.
units: US                      # bare numbers: ft, slug, s, lbf; angles in degrees

environment:
  depth: 11.3                  # ft, still-water depth of the channel (thesis 4.1)
  water_density: 1.99          # slug/ft^3 (table 4.2)
  gravity: 32.2                # ft/s^2 (table 4.2)
  waves:
    kind: stream_function      # thesis 4.2.4: stream-function theory for the regular tests
    height: 1.5                # ft (table 4.1)
    period: 2.0                # s (table 4.1)
    heading: 0                 # deg: waves travel along +x (channel axis)
    ramp: 30 s                 # thesis 4.2.1: 30 s amplitude ramp from rest
    stretching: wheeler        # ASSUMED: the thesis does not say how it took kinematics above SWL
  current:
    kind: none                 # no current in the channel

buoy:
  mass: 0.531                  # slug (table 4.2)
  shape: {kind: sphere, diameter: 13.5 in}   # thesis 4.1
  centre_of_gravity: 6.75 in   # ASSUMED: at the sphere's centre (height above the keel)
  inertia:                     # ASSUMED: between a solid sphere (2/5 m r^2 = 0.067 slug ft^2)
    axial: 0.08                # slug*ft^2  and a thin shell (2/3 m r^2 = 0.112)
    transverse: 0.08           # slug*ft^2
  attachment_points:
    tether: [0, 0, 0]          # ASSUMED: at the keel (hull frame: origin at the keel, z' up)
  drag_axial: 0.5              # table 4.2 (first value, along the vertical axis x1)
  drag_transverse: 0.5         # table 4.2
  added_mass:
    source: hulme_hemisphere   # table 4.2: "computed by KBLDYN" for the sphere; ASSUMED here as
    frequency: zero            #   the half-immersed sphere's closed form, low-frequency limit;
                               #   its C_A26 = C_A66 = 0 about the centre (= G): a sphere's
                               #   pressure loads pass through its centre
  hydrostatics: axial          # thesis: axial immersion plus waterplane moment
  initial_position: [0, 0, 0]  # ft, G; ASSUMED half-immersed (thesis: from the measured draft)
  initial_orientation: {roll: 0, pitch: 0, yaw: 0}   # deg, upright

line_types:
  rubber_tube:                 # 5/16 in surgical rubber tube (thesis 4.1, table 4.2)
    diameter: 0.013            # ft (table 4.2, sphere): the stretched tube (see the
                               #   note at the top); table 4.2's cross-section area, 4.88e-5 ft^2,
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
      coefficients: [3.15, -0.6, 0.1]   # T = 3.15 e - 0.6 e^2 + 0.1 e^3 lbf; 6.79 lbf at e = 3.02
      max_strain: 5.0          # ASSUMED valid range (surgical tubing stretches to ~6x)

lines:
  - name: tether
    line_type: rubber_tube
    length: 2.42 ft            # unstretched (table 4.2; section 4.1 says 2.41 ft, see the top)
    n_points: 31               # table 4.2: 31 integration points for the sphere
    start:
      kind: anchor
      position: [0, 0, -10.3]  # ft: "about 1 ft" above the channel bottom (thesis 4.2.2)
    end:
      kind: buoy
      point: tether

solver:                        # table 4.2 and thesis 4.2.1
  time_step: 0.066 s           # table 4.2: integration step
  duration: 99 s               # table 4.2: 1500 steps (4.2.1: 100 s runs, last 50 s compared)
  substeps: 50                 # table 4.2: 50 small steps for the sphere
  alpha: 0.5                   # table 4.2: integration control
  tolerance: 0.001             # table 4.2
  max_iterations: 50           # table 4.2
  formulation: large_angle     # thesis 4.5.2 (KBLDYN94); small_angle for its KBLDYNML runs (4.5.1)
  force_interpolation: auto    # ASSUMED: tetherdyn's default (`tangent` for this light tether,
                               #   docs/theory/coupling.md); the thesis interpolated the tension
                               #   parabolically through the last three solutions (3.7)
  # n_segments is not given: ASSUMED tetherdyn's multiple shooting, the segments chosen from the
  #   tether's stiffness and the time step; the thesis shot once from end to end (n_segments: 1).
  #   A converged step solves the same discretized problem either way.

output:
  interval: 0.066 s
