format: fisra-scenario/1
name: val-00065
description: 'generated: converging, cooperative, conflict'
duration_s: 103.7
aircraft:
- id: uav1
  start:
    north_m: 1008.43
    east_m: 377.22
    alt_m: 126.07
    airspeed_mps: 21.671
    heading_deg: 200.62
  target:
    north_m: -1134.84
    east_m: -429.22
    alt_m: 126.07
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -50.14
    east_m: 1068.88
    alt_m: 112.41
    airspeed_mps: 20.636
    heading_deg: 272.688
  target:
    north_m: 80.7
    east_m: -1717.91
    alt_m: 112.41
  sensors:
  - radar
  - adsb
- id: uav3
  start:
    north_m: -1229.71
    east_m: -435.89
    alt_m: 136.37
    airspeed_mps: 27.807
    heading_deg: 19.492
  target:
    north_m: 1350.68
    east_m: 477.45
    alt_m: 136.37
  sensors:
  - radar
  - adsb
- id: uav4
  start:
    north_m: 163.17
    east_m: -1195.95
    alt_m: 131.75
    airspeed_mps: 24.066
    heading_deg: 97.773
  target:
    north_m: -254.0
    east_m: 1860.22
    alt_m: 131.75
  sensors:
  - radar
  - adsb
