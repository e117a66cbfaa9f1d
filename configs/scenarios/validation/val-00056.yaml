format: fisra-scenario/1
name: val-00056
description: 'generated: vertical, cooperative, conflict'
duration_s: 96.4
aircraft:
- id: uav1
  start:
    north_m: -1108.14
    east_m: 273.67
    alt_m: 194.04
    airspeed_mps: 25.471
    heading_deg: 346.128
  target:
    north_m: 1799.9
    east_m: -444.51
    alt_m: 194.04
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -781.22
    east_m: 620.38
    alt_m: 122.06
    airspeed_mps: 24.703
    heading_deg: 322.058
  target:
    north_m: 1375.38
    east_m: -1061.04
    alt_m: 237.83
  climb_max_mps: 1.095
  sensors:
  - radar
  - adsb
