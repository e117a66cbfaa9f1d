format: fisra-scenario/1
name: mix-00092
description: 'generated: overtaking, adsb vs avoids+adsb-out, conflict'
duration_s: 97.8
aircraft:
- id: uav1
  start:
    north_m: -892.32
    east_m: -351.42
    alt_m: 262.37
    airspeed_mps: 20.693
    heading_deg: 21.496
  target:
    north_m: 1167.24
    east_m: 459.69
    alt_m: 262.37
  sensors:
  - adsb
- id: uav2
  start:
    north_m: -1225.19
    east_m: -323.06
    alt_m: 251.96
    airspeed_mps: 28.195
    heading_deg: 15.056
  target:
    north_m: 1826.7
    east_m: 497.9
    alt_m: 251.96
  sensors:
  - radar
  - adsb
