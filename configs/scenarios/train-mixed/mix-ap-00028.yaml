format: fisra-scenario/1
name: mix-ap-00028
description: 'generated: vertical, radar vs avoids+adsb-out, conflict'
duration_s: 99.5
aircraft:
- id: uav1
  start:
    north_m: -1158.93
    east_m: 337.52
    alt_m: 175.04
    airspeed_mps: 26.746
    heading_deg: 343.763
  target:
    north_m: 1475.77
    east_m: -429.79
    alt_m: 175.04
  sensors:
  - radar
  aircraft_profile: arduplane
- id: uav2
  start:
    north_m: 663.81
    east_m: -1087.98
    alt_m: 107.35
    airspeed_mps: 27.892
    heading_deg: 125.021
  target:
    north_m: -906.4
    east_m: 1152.79
    alt_m: 233.85
  climb_max_mps: 1.47
  sensors:
  - adsb
  aircraft_profile: arduplane
