format: fisra-scenario/1
name: val-00044
description: 'generated: vertical, cooperative, conflict'
duration_s: 90.3
aircraft:
- id: uav1
  start:
    north_m: -305.28
    east_m: 952.43
    alt_m: 157.64
    airspeed_mps: 24.333
    heading_deg: 287.772
  target:
    north_m: 589.08
    east_m: -1837.88
    alt_m: 157.64
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -670.51
    east_m: 510.65
    alt_m: 52.59
    airspeed_mps: 18.825
    heading_deg: 323.095
  target:
    north_m: 1532.43
    east_m: -1143.66
    alt_m: 231.3
  climb_max_mps: 1.841
  sensors:
  - radar
  - adsb
