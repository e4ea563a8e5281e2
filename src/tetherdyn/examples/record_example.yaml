# An irregular sea rebuilt by FFT from a surface-elevation record, as the thesis did with the
# wave gauge nearest the buoy (thesis 4.2.4). We do NOT have the thesis's gauge data: the
# bundled record_example.csv is SYNTHETIC (a sum of 60 sinusoids with random phases following
# a Pierson-Moskowitz shape, Hs about 1 ft, Tp 2 s, sampled at 0.0625 s like the experiment's
# strain gauges, 160 s long), written by the script in its header comment.
name: record_example
description: >
  Surface elevation from a (synthetic) gauge record in the OSU channel geometry, US units.
units: US

environment:
  depth: 11.3                  # ft
  water_density: 1.99          # slug/ft^3
  gravity: 32.2                # ft/s^2
  waves:
    kind: record
    file: record_example.csv   # relative to this file
    time_column: time
    elevation_column: elevation
    units: {time: s, elevation: ft}
    f_max: 2.0 Hz              # drop components above 2 Hz (4x the peak frequency)
    heading: 0
    ramp: 0 s                  # a record starts from the measured sea state
