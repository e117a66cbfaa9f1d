format: fisra-scenario/1
name: val-00088
description: 'generated: converging, cooperative, conflict'
duration_s: 106.8
aircraft:
- id: uav1
  start:
    north_m: -196.43
    east_m: 1487.65
    alt_m: 226.49
    airspeed_mps: 29.966
    heading_deg: 277.567
  target:
    north_m: 237.44
    east_m: -1778.59
    alt_m: 226.49
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -784.3
    east_m: -1003.91
    alt_m: 230.07
    airspeed_mps: 24.55
    heading_deg: 52.007
  target:
    north_m: 1115.11
    east_m: 1427.87
    alt_m: 230.07
  sensors:
  - radar
  - adsb
- id: uav3
  start:
    north_m: 1258.97
    east_m: -601.91
    alt_m: 213.87
    airspeed_mps: 29.299
    heading_deg: 154.425
  target:
    north_m: -1177.64
    east_m: 564.22
    alt_m: 213.87
  sensors:
  - radar
  - adsb
