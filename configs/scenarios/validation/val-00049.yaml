format: fisra-scenario/1
name: val-00049
description: 'generated: head-on, cooperative, conflict'
duration_s: 91.3
aircraft:
- id: uav1
  start:
    north_m: 457.46
    east_m: 887.43
    alt_m: 198.9
    airspeed_mps: 24.327
    heading_deg: 242.729
  target:
    north_m: -770.23
    east_m: -1494.16
    alt_m: 198.9
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -426.21
    east_m: -725.48
    alt_m: 180.52
    airspeed_mps: 19.052
    heading_deg: 66.746
  target:
    north_m: 678.01
    east_m: 1844.2
    alt_m: 180.52
  sensors:
  - radar
  - adsb
