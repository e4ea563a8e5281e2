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
    heading: 0                 # deg, along the channel
    ramp: 30 s                 # thesis 4.2.1
    stretching: wheeler        # ASSUMED

buoy:                          # open section; see osu_sphere_test5.yaml for the notes
  shape: sphere
  diameter: 13.5 in
  mass: 0.531 slug
  drag_coefficients: [0.5, 0.5, 0.5]
  added_mass: computed
  added_mass_coupled: {C_A62: -0.5, C_A66: 0.044}

lines:
  - name: tether
    unstretched_length: 2.42 ft
    anchor_height_above_bottom: 1 ft
    diameter: 0.013 ft
    area: 4.88e-5 ft^2
    unit_buoyant_weight: 0.00072 lbf/ft
    cdt: 0.03
    cdn: 1.2
    ca: 1.0
    n_points: 31

solver:
  dt: 0.033 s                  # thesis 4.2.1: 0.033 s for the irregular cases
  duration: 165 s              # thesis: 165 s runs, last 99 s compared
  substeps: 50
  alpha: 0.5
  tolerance: 0.001
  max_iterations: 50
