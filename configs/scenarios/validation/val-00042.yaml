format: fisra-scenario/1
name: val-00042
description: 'generated: crossing, cooperative, conflict'
duration_s: 98.5
aircraft:
- id: uav1
  start:
    north_m: -736.91
    east_m: -686.36
    alt_m: 170.95
    airspeed_mps: 22.055
    heading_deg: 42.966
  target:
    north_m: 906.37
    east_m: 844.19
    alt_m: 170.95
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -69.21
    east_m: -1212.65
    alt_m: 195.32
    airspeed_mps: 25.802
    heading_deg: 87.205
  target:
    north_m: 81.42
    east_m: 1873.0
    alt_m: 195.32
  sensors:
  - radar
  - adsb
