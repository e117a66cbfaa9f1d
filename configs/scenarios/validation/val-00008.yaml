format: fisra-scenario/1
name: val-00008
description: 'generated: crossing, cooperative, conflict'
duration_s: 105.6
aircraft:
- id: uav1
  start:
    north_m: 1456.08
    east_m: -235.48
    alt_m: 207.49
    airspeed_mps: 29.612
    heading_deg: 170.813
  target:
    north_m: -1858.54
    east_m: 300.57
    alt_m: 207.49
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -33.03
    east_m: 1097.24
    alt_m: 202.79
    airspeed_mps: 18.528
    heading_deg: 275.536
  target:
    north_m: 217.18
    east_m: -1484.38
    alt_m: 202.79
  sensors:
  - radar
  - adsb
