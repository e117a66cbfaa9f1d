format: fisra-scenario/1
name: train-00024
description: 'generated: converging, radar+adsb vs adsb-out/avoids+adsb-out, conflict'
duration_s: 102.2
aircraft:
- id: uav1
  start:
    north_m: 964.54
    east_m: 856.97
    alt_m: 186.67
    airspeed_mps: 29.909
    heading_deg: 223.055
  target:
    north_m: -738.07
    east_m: -733.81
    alt_m: 186.67
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -1235.08
    east_m: 99.2
    alt_m: 184.75
    airspeed_mps: 26.579
    heading_deg: 354.516
  target:
    north_m: 1691.15
    east_m: -181.75
    alt_m: 184.75
  sensors:
  - radar
- id: uav3
  start:
    north_m: 426.31
    east_m: -1045.54
    alt_m: 181.34
    airspeed_mps: 24.023
    heading_deg: 112.066
  target:
    north_m: -456.56
    east_m: 1132.42
    alt_m: 181.34
  sensors:
  - radar
  - adsb
  avoidance: false
