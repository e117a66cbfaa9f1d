format: fisra-scenario/1
name: train-00016
description: 'generated: crossing, radar vs avoids+adsb-out, conflict'
duration_s: 92.6
aircraft:
- id: uav1
  start:
    north_m: -589.46
    east_m: -575.51
    alt_m: 147.9
    airspeed_mps: 18.444
    heading_deg: 44.314
  target:
    north_m: 752.5
    east_m: 734.69
    alt_m: 147.9
  sensors:
  - radar
- id: uav2
  start:
    north_m: -757.28
    east_m: 832.17
    alt_m: 141.72
    airspeed_mps: 27.997
    heading_deg: 314.529
  target:
    north_m: 1339.78
    east_m: -1299.63
    alt_m: 141.72
  sensors:
  - adsb
