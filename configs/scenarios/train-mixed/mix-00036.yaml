format: fisra-scenario/1
name: mix-00036
description: 'generated: crossing, radar+adsb vs avoids+adsb-out, conflict'
duration_s: 102.4
aircraft:
- id: uav1
  start:
    north_m: -677.47
    east_m: 1064.46
    alt_m: 136.94
    airspeed_mps: 25.988
    heading_deg: 302.474
  target:
    north_m: 982.65
    east_m: -1543.97
    alt_m: 136.94
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 1100.68
    east_m: 156.85
    alt_m: 117.85
    airspeed_mps: 23.046
    heading_deg: 190.656
  target:
    north_m: -1848.65
    east_m: -398.08
    alt_m: 117.85
  sensors:
  - radar
