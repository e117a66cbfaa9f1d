format: fisra-scenario/1
name: train-00049
description: 'generated: converging, radar+adsb vs adsb-out/avoids/avoids+adsb-out, symmetric conflict'
duration_s: 100.1
aircraft:
- id: uav1
  start:
    north_m: 867.46
    east_m: -746.07
    alt_m: 153.5
    airspeed_mps: 25.983
    heading_deg: 139.302
  target:
    north_m: -872.75
    east_m: 750.63
    alt_m: 153.5
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 746.07
    east_m: 867.46
    alt_m: 153.5
    airspeed_mps: 25.983
    heading_deg: 229.302
  target:
    north_m: -750.63
    east_m: -872.75
    alt_m: 153.5
  sensors:
  - adsb
  adsb_out: false
- id: uav3
  start:
    north_m: -867.46
    east_m: 746.07
    alt_m: 153.5
    airspeed_mps: 25.983
    heading_deg: 319.302
  target:
    north_m: 872.75
    east_m: -750.63
    alt_m: 153.5
  sensors:
  - radar
  - adsb
- id: uav4
  start:
    north_m: -746.07
    east_m: -867.46
    alt_m: 153.5
    airspeed_mps: 25.983
    heading_deg: 49.302
  target:
    north_m: 750.63
    east_m: 872.75
    alt_m: 153.5
  sensors:
  - radar
  - adsb
  avoidance: false
