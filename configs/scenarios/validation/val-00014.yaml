format: fisra-scenario/1
name: val-00014
description: 'generated: crossing, cooperative, conflict'
duration_s: 100.4
aircraft:
- id: uav1
  start:
    north_m: -496.2
    east_m: -919.71
    alt_m: 165.3
    airspeed_mps: 21.183
    heading_deg: 61.652
  target:
    north_m: 898.65
    east_m: 1665.66
    alt_m: 165.3
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -344.74
    east_m: 833.22
    alt_m: 157.56
    airspeed_mps: 18.141
    heading_deg: 299.001
  target:
    north_m: 1065.29
    east_m: -1710.44
    alt_m: 157.56
  sensors:
  - radar
  - adsb
