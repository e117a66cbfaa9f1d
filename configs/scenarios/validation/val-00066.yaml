format: fisra-scenario/1
name: val-00066
description: 'generated: overtaking, radar+adsb vs adsb-out, conflict'
duration_s: 100.6
aircraft:
- id: uav1
  start:
    north_m: -922.36
    east_m: 224.35
    alt_m: 217.03
    airspeed_mps: 18.333
    heading_deg: 346.329
  target:
    north_m: 1334.47
    east_m: -324.58
    alt_m: 217.03
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -1378.61
    east_m: 446.73
    alt_m: 221.89
    airspeed_mps: 31.81
    heading_deg: 344.001
  target:
    north_m: 1794.37
    east_m: -463.04
    alt_m: 221.89
  sensors:
  - radar
  - adsb
  avoidance: false
