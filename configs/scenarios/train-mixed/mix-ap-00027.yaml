format: fisra-scenario/1
name: mix-ap-00027
description: 'generated: overtaking, radar+adsb vs dark, conflict'
duration_s: 95.9
aircraft:
- id: uav1
  start:
    north_m: 797.81
    east_m: 494.1
    alt_m: 239.5
    airspeed_mps: 20.941
    heading_deg: 211.771
  target:
    north_m: -1112.28
    east_m: -688.86
    alt_m: 239.5
  sensors:
  - radar
  - adsb
  adsb_out: false
  aircraft_profile: arduplane
- id: uav2
  start:
    north_m: 1158.57
    east_m: 611.06
    alt_m: 253.69
    airspeed_mps: 34.0
    heading_deg: 208.131
  target:
    north_m: -996.6
    east_m: -541.18
    alt_m: 253.69
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
