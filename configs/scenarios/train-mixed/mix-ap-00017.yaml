format: fisra-scenario/1
name: mix-ap-00017
description: 'generated: overtaking, radar vs avoids, conflict'
duration_s: 93.8
aircraft:
- id: uav1
  start:
    north_m: 720.63
    east_m: -464.43
    alt_m: 181.26
    airspeed_mps: 19.223
    heading_deg: 147.199
  target:
    north_m: -909.35
    east_m: 586.06
    alt_m: 181.26
  sensors:
  - radar
  adsb_out: false
  aircraft_profile: arduplane
- id: uav2
  start:
    north_m: 1053.41
    east_m: -711.42
    alt_m: 176.9
    airspeed_mps: 29.719
    heading_deg: 149.839
  target:
    north_m: -1602.45
    east_m: 831.89
    alt_m: 176.9
  sensors:
  - adsb
  adsb_out: false
  aircraft_profile: arduplane
