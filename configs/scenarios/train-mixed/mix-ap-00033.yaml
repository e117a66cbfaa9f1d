format: fisra-scenario/1
name: mix-ap-00033
description: 'generated: vertical, adsb vs avoids, conflict'
duration_s: 85.5
aircraft:
- id: uav1
  start:
    north_m: 624.87
    east_m: -557.17
    alt_m: 204.93
    airspeed_mps: 21.941
    heading_deg: 138.278
  target:
    north_m: -1434.4
    east_m: 1278.99
    alt_m: 204.93
  sensors:
  - adsb
  adsb_out: false
  aircraft_profile: arduplane
- id: uav2
  start:
    north_m: 501.42
    east_m: 654.74
    alt_m: 357.57
    airspeed_mps: 21.159
    heading_deg: 235.731
  target:
    north_m: -698.35
    east_m: -1106.11
    alt_m: 88.63
  climb_max_mps: 2.908
  sensors:
  - adsb
  adsb_out: false
  aircraft_profile: arduplane
