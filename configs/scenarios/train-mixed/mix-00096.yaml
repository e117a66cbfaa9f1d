format: fisra-scenario/1
name: mix-00096
description: 'generated: crossing, radar+adsb vs avoids+adsb-out, conflict'
duration_s: 92.5
aircraft:
- id: uav1
  start:
    north_m: -798.35
    east_m: -291.69
    alt_m: 244.55
    airspeed_mps: 19.678
    heading_deg: 20.07
  target:
    north_m: 1129.09
    east_m: 412.53
    alt_m: 244.55
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -164.39
    east_m: -982.63
    alt_m: 263.13
    airspeed_mps: 23.928
    heading_deg: 81.752
  target:
    north_m: 144.21
    east_m: 1146.46
    alt_m: 263.13
  sensors:
  - radar
  - adsb
