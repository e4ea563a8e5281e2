# OSU wave channel, April 1992, test 44: spar buoy in regular waves (thesis chapter 4,
# tables 4.1-4.2, section 4.6; /work/shared/MODEL.md section 6). US customary units like the
# thesis.
#
# Assumed values (not in the tables, or given only as figures in the thesis) are marked ASSUMED.
# The spar's moment of inertia, centre of gravity and tether point were measured (Jenkins et al.
# 1992) but are not in the thesis. The tether is the same 5/16 in surgical rubber tube as in
# osu_sphere_test5.yaml, with that example's ASSUMED tension-strain polynomial (thesis fig. 4.2
# is only a figure); only its diameter differs (table 4.2). With it the spar floats at a draft
# of about 3.52 ft (42 in of its 50 in), where the tether's pull (about 4.3 lbf at a strain of
# 1.80) balances the excess buoyancy: `tetherdyn statics osu_spar_test44` shows it.
name: osu_spar_test44
description: >
  OSU 1992 wave-channel test 44: 6.35 in x 50 in spar on a 2.42 ft rubber tether,
  stream-function wave H = 2.5 ft, T = 3.0 s, still-water depth 11.3 ft (thesis table 4.1).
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
    C_A26: -0.532              # tuned coupled coefficient (thesis's C_A62, parametric study)
    C_A66: 1.922               # tuned rotational coefficient (parametric study)
                               # ASSUMED: the tuned values refer to G (the thesis's centre of
                               #   rotation, 2.2), so reference_z is left at its default, G
  hydrostatics: axial          # thesis: axial immersion plus waterplane moment
  initial_position: [0, 0, -2.02]   # ft, G; ASSUMED draft 3.52 ft (the static state is found
                                    #   from here, solver.initial_state: static)
  initial_orientation: {roll: 0, pitch: 0, yaw: 0}   # deg, upright

line_types:
  rubber_tube:                 # 5/16 in surgical rubber tube (table 4.2)
    diameter: 0.015            # ft (table 4.2, spar)
    weight_per_length: 0.00072 # lbf/ft, unit buoyant weight (table 4.2)
    mass_per_length: 3.74e-4   # slug/ft, ASSUMED: w/g + rho pi d^2/4 (the water inside moves
                               #   with the tube)
    cdn: 1.2
    cdt: 0.03
    can: 1.0                   # table 4.2: C_A
    cat: 0.0
    law:                       # ASSUMED coefficients, as in osu_sphere_test5.yaml: T in lbf
      kind: polynomial
      coefficients: [3.15, -0.6, 0.1]   # T = 3.15 e - 0.6 e^2 + 0.1 e^3 lbf; 4.3 lbf at e = 1.80
      max_strain: 5.0          # ASSUMED valid range (surgical tubing stretches to ~6x)

lines:
  - name: tether
    line_type: rubber_tube
    length: 2.42 ft            # unstretched (table 4.2)
    n_points: 21               # table 4.2: 21 integration points for the spar
    start:
      kind: anchor
      position: [0, 0, -10.3]  # ft: "about 1 ft" above the channel bottom (thesis 4.2.2)
    end:
      kind: buoy
      point: tether

solver:                        # table 4.2 and thesis 4.2.1
  time_step: 0.066 s
  duration: 99 s               # 1500 steps (thesis: 100 s runs, last 50 s compared)
  substeps: 20                 # table 4.2: 20 small steps for the spar
  alpha: 0.5
  tolerance: 0.001
  max_iterations: 50
  formulation: large_angle     # thesis 4.6.2; the small-angle run of 4.6.1 uses small_angle

output:
  interval: 0.066 s
