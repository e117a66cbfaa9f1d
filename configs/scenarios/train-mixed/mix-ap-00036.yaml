format: fisra-scenario/1
name: mix-ap-00036
description: 'generated: crossing, radar+adsb vs avoids+adsb-out, conflict'
duration_s: 102.4
aircraft:
- id: uav1
  start:
    north_m: -1146.32
    east_m: -257.26
    alt_m: 205.25
    airspeed_mps: 25.914
    heading_deg: 12.649
  target:
    north_m: 1078.12
    east_m: 241.96
    alt_m: 205.25
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: uav2
  start:
    north_m: -775.33
    east_m: 596.55
    alt_m: 185.81
    airspeed_mps: 19.322
    heading_deg: 323.238
  target:
    north_m: 1357.1
    east_m: -996.52
    alt_m: 185.81
  sensors:
  - adsb
  aircraft_profile: arduplane
