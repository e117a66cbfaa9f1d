format: fisra-scenario/1
name: train-00007
description: 'generated: converging, cooperative, symmetric conflict'
duration_s: 91.4
aircraft:
- id: uav1
  start:
    north_m: -679.93
    east_m: 669.43
    alt_m: 242.1
    airspeed_mps: 23.051
    heading_deg: 315.446
  target:
    north_m: 1186.45
    east_m: -1168.12
    alt_m: 242.1
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -669.43
    east_m: -679.93
    alt_m: 242.1
    airspeed_mps: 23.051
    heading_deg: 45.446
  target:
    north_m: 1168.12
    east_m: 1186.45
    alt_m: 242.1
  sensors:
  - radar
  - adsb
- id: uav3
  start:
    north_m: 679.93
    east_m: -669.43
    alt_m: 242.1
    airspeed_mps: 23.051
    heading_deg: 135.446
  target:
    north_m: -1186.45
    east_m: 1168.12
    alt_m: 242.1
  sensors:
  - radar
  - adsb
- id: uav4
  start:
    north_m: 669.43
    east_m: 679.93
    alt_m: 242.1
    airspeed_mps: 23.051
    heading_deg: 225.446
  target:
    north_m: -1168.12
    east_m: -1186.45
    alt_m: 242.1
  sensors:
  - radar
  - adsb
