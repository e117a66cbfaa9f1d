format: fisra-scenario/1
name: val-00010
description: 'generated: crossing, radar+adsb vs adsb-out, conflict'
duration_s: 95.6
aircraft:
- id: uav1
  start:
    north_m: -650.6
    east_m: -840.4
    alt_m: 225.46
    airspeed_mps: 25.412
    heading_deg: 52.255
  target:
    north_m: 769.51
    east_m: 994.0
    alt_m: 225.46
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 248.97
    east_m: 846.01
    alt_m: 218.13
    airspeed_mps: 19.905
    heading_deg: 260.669
  target:
    north_m: -85.34
    east_m: -1188.51
    alt_m: 218.13
  sensors:
  - radar
  - adsb
  avoidance: false
