# OSU wave channel, April 1992, test 59: disc buoy in regular waves (thesis chapter 4,
# tables 4.1-4.2, section 4.4; /work/shared/MODEL.md section 6). US customary units like the
# thesis.
#
# Assumed values (not in the tables, or given only as figures in the thesis) are marked ASSUMED.
# The hull is modelled as a vertical flat-ended cylinder, 22 in across and 6 in deep (the
# NDBC-type disc of thesis 4.1 has a flat bottom and flat deck). The thesis treated it as an
# oblate spheroid only to compute its added mass (4.2.3); those coefficients are given here
# directly from table 4.2, so the spheroid is not needed. The disc's moment of inertia, centre of
# gravity and tether point were measured (Jenkins et al. 1992) but are not in the thesis. The
# tether is the 5/16 in surgical rubber tube of osu_sphere_test5.yaml, with that example's
# ASSUMED tension-strain polynomial. With it the disc floats at a draft of about 0.165 ft (2 in),
# the tether (strain 3.19) pulling about 7.2 lbf: `tetherdyn statics osu_disc_test59` shows it.
name: osu_disc_test59
description: >
  OSU 1992 wave-channel test 59: 22 in x 6 in disc on a 2.42 ft rubber tether, stream-function
  wave H = 2.5 ft, T = 3.0 s, still-water depth 11.3 ft (thesis table 4.1).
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
  mass: 0.644                  # slug (table 4.2)
  shape: {kind: cylinder, diameter: 22 in, height: 6 in}   # see the note above
  centre_of_gravity: 3 in      # ASSUMED: at mid-depth (a homogeneous hull)
  inertia:                     # ASSUMED: uniform solid disc
    axial: 0.27                # slug*ft^2, m r^2 / 2
    transverse: 0.149          # slug*ft^2, m (3 r^2 + h^2) / 12
  attachment_points:
    tether: [0, 0, 0]          # ASSUMED: at the keel, on the axis (hull frame: origin at the keel)
  drag_axial: 0.5              # table 4.2 (first value, along the vertical axis x1)
  drag_transverse: 0.5         # table 4.2
  added_mass:
    source: user               # table 4.2 (thesis: oblate-spheroid values, 4.2.3)
    C_A11: 2.225               # axial (heave)
    C_A22: 0.291               # transverse
    C_A33: 0.291
    C_A26: 0.1887              # tuned coupled coefficient (thesis's C_A62, parametric study)
    C_A66: 0.1434              # tuned rotational coefficient (parametric study)
                               # ASSUMED: the tuned values refer to G (the thesis's centre of
                               #   rotation, 2.2), so reference_z is left at its default, G
  hydrostatics: axial          # thesis: axial immersion plus waterplane moment
  initial_position: [0, 0, 0.085]   # ft, G; ASSUMED draft 0.165 ft (the static state is found
                                    #   from here, solver.initial_state: static)
  initial_orientation: {roll: 0, pitch: 0, yaw: 0}   # deg, upright

line_types:
  rubber_tube:                 # 5/16 in surgical rubber tube (table 4.2)
    diameter: 0.013            # ft (table 4.2, disc)
    weight_per_length: 0.00072 # lbf/ft, unit buoyant weight (table 4.2)
    mass_per_length: 2.87e-4   # slug/ft, ASSUMED: w/g + rho pi d^2/4 (the water inside moves
                               #   with the tube)
    cdn: 1.2
    cdt: 0.03
    can: 1.0                   # table 4.2: C_A
    cat: 0.0
    law:                       # ASSUMED coefficients, as in osu_sphere_test5.yaml: T in lbf
      kind: polynomial
      coefficients: [3.15, -0.6, 0.1]   # T = 3.15 e - 0.6 e^2 + 0.1 e^3 lbf; 7.2 lbf at e = 3.19
      max_strain: 5.0          # ASSUMED valid range (surgical tubing stretches to ~6x)

lines:
  - name: tether
    line_type: rubber_tube
    length: 2.42 ft            # unstretched (table 4.2)
    n_points: 21               # table 4.2: 21 integration points for the disc
    start:
      kind: anchor
      position: [0, 0, -10.3]  # ft: "about 1 ft" above the channel bottom (thesis 4.2.2)
    end:
      kind: buoy
      point: tether

solver:                        # table 4.2 and thesis 4.2.1
  time_step: 0.066 s
  duration: 99 s               # 1500 steps (thesis: 100 s runs, last 50 s compared)
  substeps: 50                 # table 4.2: 50 small steps for the disc
  alpha: 0.5
  tolerance: 0.001
  max_iterations: 50
  formulation: large_angle     # thesis 4.4; the small-angle runs use small_angle

output:
  interval: 0.066 s
