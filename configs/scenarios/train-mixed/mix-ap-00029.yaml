format: fisra-scenario/1
name: mix-ap-00029
description: 'generated: converging, radar vs adsb-out/avoids/dark, conflict'
duration_s: 93.7
aircraft:
- id: uav1
  start:
    north_m: 876.54
    east_m: -513.58
    alt_m: 251.26
    airspeed_mps: 25.328
    heading_deg: 150.959
  target:
    north_m: -1001.99
    east_m: 529.47
    alt_m: 251.26
  sensors:
  - radar
  adsb_out: false
  aircraft_profile: arduplane
- id: uav2
  start:
    north_m: 668.09
    east_m: 982.06
    alt_m: 256.1
    airspeed_mps: 28.299
    heading_deg: 235.601
  target:
    north_m: -783.46
    east_m: -1137.96
    alt_m: 256.1
  sensors:
  - adsb
  adsb_out: false
  aircraft_profile: arduplane
- id: uav3
  start:
    north_m: -1088.42
    east_m: 415.49
    alt_m: 246.69
    airspeed_mps: 28.341
    heading_deg: 339.729
  target:
    north_m: 1468.63
    east_m: -528.93
    alt_m: 246.69
  sensors:
  - adsb
  avoidance: false
  adsb_out: false
- id: uav4
  start:
    north_m: -623.74
    east_m: -900.52
    alt_m: 265.02
    airspeed_mps: 27.101
    heading_deg: 55.366
  target:
    north_m: 830.9
    east_m: 1205.46
    alt_m: 265.02
  sensors:
  - adsb
  avoidance: false
