format: fisra-scenario/1
name: mix-ap-00002
description: 'generated: overtaking, radar+adsb vs adsb-out, conflict'
duration_s: 101.6
aircraft:
- id: uav1
  start:
    north_m: -384.89
    east_m: -952.52
    alt_m: 164.93
    airspeed_mps: 21.38
    heading_deg: 67.998
  target:
    north_m: 392.28
    east_m: 970.81
    alt_m: 164.93
  sensors:
  - radar
  - adsb
  adsb_out: false
  aircraft_profile: arduplane
- id: uav2
  start:
    north_m: -326.35
    east_m: -1439.1
    alt_m: 174.23
    airspeed_mps: 32.39
    heading_deg: 77.659
  target:
    north_m: 234.99
    east_m: 1126.68
    alt_m: 174.23
  sensors:
  - adsb
  avoidance: false
