# OSU wave channel, April 1992, test 5: sphere buoy in regular waves (thesis chapter 4,
# tables 4.1-4.2; /work/shared/MODEL.md section 6). US customary units like the thesis.
#
# Assumed values (not in the tables, or given only as figures in the thesis) are marked ASSUMED.
# The buoy's moment of inertia, centre of gravity and tether point were measured (Jenkins et al.
# 1992) but are not in the thesis; the tether's tension-strain polynomial is shown only as a
# figure (thesis fig. 4.2) and was then recalibrated to the measured initial tension and draft
# (thesis 4.2.5). Here the polynomial is chosen so that the tether, stretched from an anchor
# 1 ft above the bottom to the keel of the half-immersed sphere, carries the sphere's net
# buoyancy (6.79 lbf): `tetherdyn statics osu_sphere_test5` shows it.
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
    C_A26: -0.5                # tuned coupled coefficient (thesis's C_A62, parametric study)
    C_A66: 0.044               # tuned rotational coefficient (parametric study)
  hydrostatics: axial          # thesis: axial immersion plus waterplane moment
  initial_position: [0, 0, 0]  # ft, G; ASSUMED half-immersed (thesis: from the measured draft)
  initial_orientation: {roll: 0, pitch: 0, yaw: 0}   # deg, upright

line_types:
  rubber_tube:                 # 5/16 in surgical rubber tube (table 4.2)
    diameter: 0.013            # ft
    weight_per_length: 0.00072 # lbf/ft, unit buoyant weight (table 4.2)
    mass_per_length: 2.87e-4   # slug/ft, ASSUMED: w/g + rho pi d^2/4 (the water inside moves
                               #   with the tube)
    cdn: 1.2
    cdt: 0.03
    can: 1.0                   # table 4.2: C_A
    cat: 0.0
    law:                       # ASSUMED coefficients (thesis fig. 4.2, recalibrated): T in lbf
      kind: polynomial
      coefficients: [3.15, -0.6, 0.1]   # T = 3.15 e - 0.6 e^2 + 0.1 e^3 lbf; 6.79 lbf at e = 3.02
      max_strain: 5.0          # ASSUMED valid range (surgical tubing stretches to ~6x)

lines:
  - name: tether
    line_type: rubber_tube
    length: 2.42 ft            # unstretched (table 4.2)
    n_points: 31               # table 4.2: 31 integration points for the sphere
    start:
      kind: anchor
      position: [0, 0, -10.3]  # ft: "about 1 ft" above the channel bottom (thesis 4.2.2)
    end:
      kind: buoy
      point: tether

solver:                        # table 4.2 and thesis 4.2.1
  time_step: 0.066 s
  duration: 99 s               # 1500 steps (thesis: 100 s runs, last 50 s compared)
  substeps: 50
  alpha: 0.5
  tolerance: 0.001
  max_iterations: 50
  formulation: large_angle     # thesis 4.2.2

output:
  interval: 0.066 s
