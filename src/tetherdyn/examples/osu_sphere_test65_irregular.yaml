# OSU wave channel, April 1992, test 65: sphere buoy in irregular waves (thesis chapter 4,
# tables 4.1-4.2; /work/shared/MODEL.md section 6). US customary units like the thesis.
#
# The thesis drove this case with linear components fitted to the record of the wave gauge
# nearest the buoy (thesis 4.2.4); that record is not available, so this example uses a JONSWAP
# realization with the test's Hs and Tp instead (the wave maker itself produced a JONSWAP
# realization, thesis 4.1). Assumed values are marked ASSUMED.
name: osu_sphere_test65_irregular
description: >
  OSU 1992 wave-channel test 65: 13.5 in sphere on a 2.42 ft rubber tether in an irregular
  JONSWAP sea Hs = 1.0 ft, Tp = 2.0 s, still-water depth 11.3 ft.
units: US

environment:
  depth: 11.3                  # ft
  water_density: 1.99          # slug/ft^3
  gravity: 32.2                # ft/s^2
  waves:
    kind: jonswap
    hs: 1.0                    # ft (table 4.1)
    tp: 2.0                    # s (table 4.1)
    gamma: 3.3                 # ASSUMED: mean JONSWAP peak enhancement (not stated in the thesis)
    seed: 65                   # ASSUMED: any seed; fixed so that the sea is reproducible
    n_components: 200          # ASSUMED
    f_max: 1.0                 # Hz = 2/Tp, ASSUMED: the buoy's strip model (Froude-Krylov and
                               #   drag on axis strips, waterplane plane fit) assumes waves long
                               #   against the sphere; at 1 Hz the wave is 5.1 ft = 4.6 diameters
                               #   (k r = 0.69). Shorter components (the default cut is 5/Tp,
                               #   waves down to 0.7 diameter) gave the model a wave pitch moment
                               #   about the centre the real sphere has not, at its 0.9 s pitch
                               #   period on the tether
                               #   (the cut drops 4.8 % of the variance: Hs 2.4 % lower)
    heading: 0                 # deg, along the channel
    ramp: 30 s                 # thesis 4.2.1
    stretching: wheeler        # ASSUMED

# buoy, tether and solver as in osu_sphere_test5.yaml (see the notes there), except the
# rotational added mass (see added_mass below)
buoy:
  mass: 0.531                  # slug (table 4.2)
  shape: {kind: sphere, diameter: 13.5 in}
  centre_of_gravity: 6.75 in   # ASSUMED: at the sphere's centre (height above the keel)
  inertia:                     # ASSUMED: between a solid sphere (2/5 m r^2 = 0.067 slug ft^2)
    axial: 0.08                # slug*ft^2  and a thin shell (2/3 m r^2 = 0.112)
    transverse: 0.08           # slug*ft^2
  attachment_points:
    tether: [0, 0, 0]          # ASSUMED: at the keel (hull frame: origin at the keel, z' up)
  drag_axial: 0.5              # table 4.2 (first value, along the vertical axis x1)
  drag_transverse: 0.5         # table 4.2
  added_mass:
    source: hulme_hemisphere   # thesis: computed by the program for the sphere; ASSUMED here
    frequency: zero            #   as the half-immersed sphere's closed form, low-frequency limit
    # C_A26 = C_A66 = 0 (the closed form's values): a sphere's pressure loads all pass through
    #   its centre, here G, so it has no surge-pitch or pitch added mass about G. NOT the
    #   thesis's C_A62 = -0.5, C_A66 = 0.044, which were tuned to the pitch of the regular
    #   test 5 (T = 3 s): with them the coupled pitch mode's effective inertia falls from 0.090
    #   to 0.042 slug ft^2 (pitch period 0.94 -> 0.64 s, inside this sea's spectrum), and the
    #   fluid-inertia term C_A26 u_dot drives it; the run diverged in pitch (33 deg by 15 s).
  hydrostatics: axial          # thesis: axial immersion plus waterplane moment
  initial_position: [0, 0, 0]  # ft, G; ASSUMED half-immersed (thesis: from the measured draft)
  initial_orientation: {roll: 0, pitch: 0, yaw: 0}   # deg, upright

line_types:
  rubber_tube:                 # 5/16 in surgical rubber tube (table 4.2)
    diameter: 0.013            # ft (table 4.2, sphere); table 4.2 cross-section 4.88e-5 ft^2
                               #   is not used (ASSUMED the rubber wall's, which the tension law
                               #   already accounts for; see osu_sphere_test5.yaml)
    weight_per_length: 0.00072 # lbf/ft, unit buoyant weight (table 4.2)
    mass_per_length: 2.87e-4   # slug/ft, ASSUMED: w/g + rho pi d^2/4 (the water inside moves
                               #   with the tube)
    cdn: 1.2                   # table 4.2
    cdt: 0.03                  # table 4.2
    can: 1.0                   # table 4.2: C_A
    cat: 0.0                   # ASSUMED: no tangential added mass (the thesis's cable model has
                               #   only the normal one; table 4.2 gives one C_A)
    law:                       # ASSUMED coefficients (thesis fig. 4.2, recalibrated): T in lbf
      kind: polynomial
      coefficients: [3.15, -0.6, 0.1]   # T = 3.15 e - 0.6 e^2 + 0.1 e^3 lbf; 6.79 lbf at e = 3.02
      max_strain: 5.0          # ASSUMED valid range (surgical tubing stretches to ~6x)

lines:
  - name: tether
    line_type: rubber_tube
    length: 2.42 ft            # unstretched (table 4.2; section 4.1 says 2.41 ft)
    n_points: 31               # table 4.2: 31 integration points for the sphere
    start:
      kind: anchor
      position: [0, 0, -10.3]  # ft: "about 1 ft" above the channel bottom (thesis 4.2.2)
    end:
      kind: buoy
      point: tether

solver:                        # table 4.2 and thesis 4.2.1
  time_step: 0.033 s           # thesis 4.2.1: 0.033 s for the irregular cases
  duration: 165 s              # thesis: 165 s runs, last 99 s compared
  substeps: 50                 # table 4.2: 50 small steps for the sphere
  alpha: 0.5                   # table 4.2: integration control
  tolerance: 0.001             # table 4.2
  max_iterations: 50           # table 4.2
  formulation: large_angle     # thesis 4.7: irregular cases with the large-angle formulation
  force_interpolation: auto    # ASSUMED: tetherdyn's default (`tangent` for this light tether,
                               #   docs/theory/coupling.md); the thesis interpolated the tension
                               #   parabolically through the last three solutions (3.7)
  # n_segments is not given: ASSUMED tetherdyn's multiple shooting, the segments chosen from the
  #   tether's stiffness and the time step; the thesis shot once from end to end (n_segments: 1).
  #   A converged step solves the same discretized problem either way.

output:
  interval: 0.033 s
