format: fisra-scenario/1
name: val-00080
description: 'generated: crossing, cooperative, conflict'
duration_s: 86.6
aircraft:
- id: uav1
  start:
    north_m: 792.93
    east_m: -68.94
    alt_m: 130.18
    airspeed_mps: 20.178
    heading_deg: 175.031
  target:
    north_m: -1866.39
    east_m: 162.27
    alt_m: 130.18
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 359.85
    east_m: -691.92
    alt_m: 127.01
    airspeed_mps: 21.874
    heading_deg: 119.823
  target:
    north_m: -901.71
    east_m: 1508.81
    alt_m: 127.01
  sensors:
  - radar
  - adsb
