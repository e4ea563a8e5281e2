# A single chain mooring line in 100 m of water, part of it resting on the seabed (SI units).
# The geometry is that of the worked example B of Irvine's elastic catenary in
# docs/validation (validation-refs.md section 1: L = 250 m, w = 1000 N/m, EA = 5e8 N, fairlead
# 220 m from the anchor horizontally and 50 m above it, no seabed friction), whose closed-form
# fairlead tension is H = 16 955.52 N, V = 64 768.75 N. `tetherdyn statics chain_catenary`
# solves it by direct integration (the seabed is an elastic foundation, so it differs from the
# rigid-seabed closed form by about 1e-4).
#
# ASSUMED (not part of the worked example, used by the dynamics only): the drag and added-mass
# coefficients (typical of studless chain on its nominal diameter), the mass per length (chosen
# so that the submerged weight of a 0.09 m volume-equivalent diameter is the example's
# 1000 N/m in 1025 kg/m^3 water with g = 9.81), the seabed stiffness and damping, and the
# fairlead's surge motion (5 m, 10 s, ramped up over its first 10 s). `tetherdyn run
# chain_catenary` runs the line alone (docs/outputs.md, "Lines without a buoy").
name: chain_catenary
description: >
  250 m chain (w = 1000 N/m, EA = 500 MN) from an anchor on the seabed at 100 m depth to a
  fairlead 50 m below the surface and 220 m away, the fairlead surging 5 m at 10 s after a
  10 s ramp.
units: SI

environment:
  depth: 100                   # m
  water_density: 1025          # kg/m^3
  gravity: 9.81                # m/s^2
  seabed:
    stiffness: 1.0e6           # N/m per m of line: rests w/k = 1 mm deep (ASSUMED)
    damping: 1.0e4             # N s/m^2, dynamics only (ASSUMED)
    friction: 0.0              # C_B = 0 as in the worked example (statics is frictionless)

line_types:
  chain:
    diameter: 0.09             # m, volume-equivalent (ASSUMED)
    mass_per_length: 108.46    # kg/m (ASSUMED: 1000/9.81 + 1025 pi 0.09^2/4)
    weight_per_length: 1000    # N/m submerged (worked example B)
    cdn: 2.4                   # ASSUMED, studless chain
    cdt: 1.15                  # ASSUMED
    can: 1.0                   # ASSUMED
    cat: 0.5                   # ASSUMED
    law: {kind: elastic, ea: 5.0e8}   # N (worked example B)

lines:
  - name: chain
    line_type: chain
    length: 250                # m, unstretched
    n_points: 41
    start:
      kind: anchor
      position: [-220, 0, -100]        # on the seabed
    end:
      kind: sinusoidal                 # fairlead surging along x; at t = 0 it is at center
      center: [0, 0, -50]
      amplitude: [5, 0, 0]             # m (ASSUMED)
      period: 10 s                     # (ASSUMED)
      phase: 0
      ramp: 10 s                       # amplitude ramped up from rest over 10 s (ASSUMED)

solver:
  time_step: 0.1 s             # ASSUMED
  duration: 60 s               # ASSUMED
  alpha: 0.5
