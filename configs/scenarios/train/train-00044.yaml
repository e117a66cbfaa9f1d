format: fisra-scenario/1
name: train-00044
description: 'generated: converging, adsb vs adsb-out/avoids+adsb-out, conflict'
duration_s: 85.4
aircraft:
- id: uav1
  start:
    north_m: -726.41
    east_m: 634.37
    alt_m: 160.72
    airspeed_mps: 28.687
    heading_deg: 318.045
  target:
    north_m: 790.51
    east_m: -729.32
    alt_m: 160.72
  sensors:
  - adsb
- id: uav2
  start:
    north_m: -189.88
    east_m: -860.03
    alt_m: 159.67
    airspeed_mps: 23.855
    heading_deg: 78.22
  target:
    north_m: 290.1
    east_m: 1441.46
    alt_m: 159.67
  sensors:
  - radar
- id: uav3
  start:
    north_m: 839.22
    east_m: 325.1
    alt_m: 167.24
    airspeed_mps: 24.713
    heading_deg: 200.695
  target:
    north_m: -1215.86
    east_m: -451.24
    alt_m: 167.24
  sensors:
  - radar
  - adsb
  avoidance: false
