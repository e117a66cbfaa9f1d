format: fisra-scenario/1
name: mix-00042
description: 'generated: overtaking, radar vs adsb-out, conflict'
duration_s: 101.6
aircraft:
- id: uav1
  start:
    north_m: -415.31
    east_m: 938.58
    alt_m: 245.06
    airspeed_mps: 20.462
    heading_deg: 293.869
  target:
    north_m: 632.9
    east_m: -1430.32
    alt_m: 245.06
  sensors:
  - radar
- id: uav2
  start:
    north_m: -603.86
    east_m: 1305.85
    alt_m: 256.7
    airspeed_mps: 28.7
    heading_deg: 298.673
  target:
    north_m: 993.95
    east_m: -1615.9
    alt_m: 256.7
  sensors:
  - radar
  avoidance: false
