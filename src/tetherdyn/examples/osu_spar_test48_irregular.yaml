# OSU wave channel, April 1992, test 48: spar buoy in irregular waves (thesis chapter 4,
# tables 4.1-4.2, section 4.6.3 and figures 4.53-4.60; /work/shared/MODEL.md section 6). US
# customary units like the thesis.
#
# The thesis drove this case with linear components fitted to the record of the wave gauge
# nearest the buoy (thesis 4.2.4); that record is not available, so this example uses a JONSWAP
# realization with the test's Hs and Tp instead (the wave maker itself produced a JONSWAP
# realization, thesis 4.1). Assumed values are marked ASSUMED. The buoy and its tether are
# those of osu_spar_test44.yaml (see the notes there: the spar's inertia, centre of gravity and
# tether point, and the tether's tension-strain polynomial, are ASSUMED); only the sea, the
# time step and the duration differ.
name: osu_spar_test48_irregular
description: >
  OSU 1992 wave-channel test 48: 6.35 in x 50 in spar on a 2.42 ft rubber tether in an
  irregular JONSWAP sea Hs = 2.0 ft, Tp = 3.0 s, still-water depth 11.3 ft (thesis table 4.1).
units: US                      # bare numbers: ft, slug, s, lbf; angles in degrees

environment:
  depth: 11.3                  # ft, still-water depth of the channel
  water_density: 1.99          # slug/ft^3 (table 4.2)
  gravity: 32.2                # ft/s^2 (table 4.2)
  waves:
    kind: jonswap
    hs: 2.0                    # ft (table 4.1)
    tp: 3.0                    # s (table 4.1)
    gamma: 3.3                 # ASSUMED: mean JONSWAP peak enhancement (not stated in the thesis)
    seed: 48                   # ASSUMED: any seed; fixed so that the sea is reproducible
    n_components: 200          # ASSUMED
    heading: 0                 # deg, along the channel
    ramp: 30 s                 # thesis 4.2.1
    stretching: wheeler        # ASSUMED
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
    C_A11: 0.039               # axial (heave)
    C_A22: 0.939               # transverse
    C_A33: 0.939
    C_A26: -0.532              # TUNED coupled coefficient (thesis 4.6.2); table 4.2: -0.579
    C_A66: 1.922               # TUNED rotational coefficient (thesis 4.6.2); table 4.2: 0.904
                               # ASSUMED tuned: thesis 4.7 reuses "the parameters used in the
                               #   regular wave cases" without saying which set
                               # ASSUMED: the tuned values refer to G (the thesis's centre of
                               #   rotation, 2.2), so reference_z is left at its default, G
  hydrostatics: axial          # thesis: axial immersion plus waterplane moment
  initial_position: [0, 0, -2.02]   # ft, G; ASSUMED draft 3.52 ft (the static state is found
                                    #   from here, solver.initial_state: static)
  initial_orientation: {roll: 0, pitch: 0, yaw: 0}   # deg, upright

line_types:
  rubber_tube:                 # 5/16 in surgical rubber tube (table 4.2)
    diameter: 0.015            # ft (table 4.2, spar); table 4.2 cross-section area 6.57e-5 ft^2
                               #   is not used (ASSUMED the rubber wall's, which the tension law
                               #   already accounts for; see osu_spar_test44.yaml)
    weight_per_length: 0.00072 # lbf/ft, unit buoyant weight (table 4.2)
    mass_per_length: 3.74e-4   # slug/ft, ASSUMED: w/g + rho pi d^2/4 (the water inside moves
                               #   with the tube)
    cdn: 1.2                   # table 4.2
    cdt: 0.03                  # table 4.2
    can: 1.0                   # table 4.2: C_A
    cat: 0.0                   # ASSUMED: no tangential added mass (the thesis's cable model has
                               #   only the normal one; table 4.2 gives one C_A)
    law:                       # ASSUMED coefficients, as in osu_sphere_test5.yaml: T in lbf
      kind: polynomial
      coefficients: [3.15, -0.6, 0.1]   # T = 3.15 e - 0.6 e^2 + 0.1 e^3 lbf; 4.3 lbf at e = 1.80
      max_strain: 5.0          # ASSUMED valid range (surgical tubing stretches to ~6x)

lines:
  - name: tether
    line_type: rubber_tube
    length: 2.42 ft            # unstretched (table 4.2; section 4.1 says 2.41 ft)
    n_points: 21               # table 4.2: 21 integration points for the spar
    start:
      kind: anchor
      position: [0, 0, -10.3]  # ft: "about 1 ft" above the channel bottom (thesis 4.2.2)
    end:
      kind: buoy
      point: tether

solver:                        # table 4.2 and thesis 4.2.1
  time_step: 0.033 s           # thesis 4.2.1: 0.033 s for the irregular cases
  duration: 165 s              # thesis: 165 s runs, last 99 s compared
  substeps: 20                 # table 4.2: 20 small steps for the spar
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
