format: fisra-scenario/1
name: mix-ap-00013
description: 'generated: vertical, radar+adsb vs avoids, conflict'
duration_s: 102.0
aircraft:
- id: uav1
  start:
    north_m: 1017.61
    east_m: -498.6
    alt_m: 241.51
    airspeed_mps: 23.428
    heading_deg: 153.896
  target:
    north_m: -1434.88
    east_m: 703.05
    alt_m: 241.51
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: uav2
  start:
    north_m: 771.84
    east_m: 1093.0
    alt_m: 96.95
    airspeed_mps: 28.171
    heading_deg: 236.993
  target:
    north_m: -665.45
    east_m: -1119.6
    alt_m: 339.72
  climb_max_mps: 2.455
  sensors:
  - radar
  adsb_out: false
  aircraft_profile: arduplane
