# OSU wave channel, April 1992, test 5: sphere buoy in regular waves (thesis chapter 4,
# tables 4.1-4.2; /work/shared/MODEL.md section 6). US customary units like the thesis.
#
# Assumed values (not in the tables, or given only as figures in the thesis) are marked ASSUMED.
# The buoy and lines sections are open for now (their schema comes with a later release): they
# carry the table values as data and are passed through unchanged by `tetherdyn check`.
name: osu_sphere_test5
description: >
  OSU 1992 wave-channel test 5: 13.5 in sphere on a 2.42 ft rubber tether, stream-function wave
  H = 2.5 ft, T = 3.0 s, still-water depth 11.3 ft (thesis table 4.1).
units: US                      # bare numbers: ft, slug, s, lbf; angles in degrees

environment:
  depth: 11.3                  # ft, still-water depth of the channel
  water_density: 1.99          # slug/ft^3 (table 4.2)
  gravity: 32.2                # ft/s^2 (table 4.2)
  waves:
    kind: stream_function      # thesis 4.2.4: stream-function theory for the regular tests
    height: 2.5                # ft (table 4.1)
    period: 3.0                # s (table 4.1)
    heading: 0                 # deg: waves travel along +x (channel axis)
    ramp: 30 s                 # thesis 4.2.1: 30 s amplitude ramp from rest
    stretching: wheeler        # ASSUMED: the thesis does not say how kinematics above SWL were taken
  current:
    kind: none                 # no current in the channel

buoy:                          # open section; values from table 4.2
  shape: sphere
  diameter: 13.5 in
  mass: 0.531 slug
  drag_coefficients: [0.5, 0.5, 0.5]
  added_mass: computed         # thesis: computed by the program for the sphere
  added_mass_coupled: {C_A62: -0.5, C_A66: 0.044}   # tuned values (thesis parametric study)
  # ASSUMED / unknown: moment of inertia, centre of gravity and tether point are given only in
  # Jenkins et al. (1992), not in the thesis; the initial draft came from the measured tension.

lines:                         # open section; values from table 4.2
  - name: tether
    material: 5/16 in surgical rubber tube
    unstretched_length: 2.42 ft
    anchor_height_above_bottom: 1 ft   # "about 1 ft" (thesis 4.2.2)
    diameter: 0.013 ft
    area: 4.88e-5 ft^2
    unit_buoyant_weight: 0.00072 lbf/ft
    cdt: 0.03
    cdn: 1.2
    ca: 1.0
    n_points: 31                       # integration points for the sphere tether
    # ASSUMED / unknown: the tension-strain polynomial (thesis figure 4.2 only, then calibrated).

solver:                        # open section; table 4.2 and thesis 4.2.1
  dt: 0.066 s
  steps: 1500                  # 99 s (thesis: 100 s runs, last 50 s compared)
  substeps: 50
  alpha: 0.5
  tolerance: 0.001
  max_iterations: 50

output: {}
