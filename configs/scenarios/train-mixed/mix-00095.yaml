format: fisra-scenario/1
name: mix-00095
description: 'generated: head-on, adsb vs dark, conflict'
duration_s: 104.1
aircraft:
- id: uav1
  start:
    north_m: -84.89
    east_m: -1116.55
    alt_m: 181.38
    airspeed_mps: 21.63
    heading_deg: 85.652
  target:
    north_m: 143.46
    east_m: 1886.93
    alt_m: 181.38
  sensors:
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: 84.49
    east_m: 1305.4
    alt_m: 183.33
    airspeed_mps: 26.847
    heading_deg: 266.88
  target:
    north_m: -78.33
    east_m: -1681.88
    alt_m: 183.33
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
