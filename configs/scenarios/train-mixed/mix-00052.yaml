format: fisra-scenario/1
name: mix-00052
description: 'generated: overtaking, radar vs avoids+adsb-out, conflict'
duration_s: 101.4
aircraft:
- id: uav1
  start:
    north_m: -664.53
    east_m: 822.04
    alt_m: 235.75
    airspeed_mps: 20.96
    heading_deg: 308.952
  target:
    north_m: 1239.3
    east_m: -1533.05
    alt_m: 235.75
  sensors:
  - radar
- id: uav2
  start:
    north_m: -903.16
    east_m: 1226.85
    alt_m: 226.92
    airspeed_mps: 33.881
    heading_deg: 310.164
  target:
    north_m: 1048.25
    east_m: -1085.23
    alt_m: 226.92
  sensors:
  - radar
