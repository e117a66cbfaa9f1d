format: fisra-scenario/1
name: train-00020
description: 'generated: crossing, cooperative, conflict'
duration_s: 104.5
aircraft:
- id: uav1
  start:
    north_m: -393.62
    east_m: 1122.34
    alt_m: 164.46
    airspeed_mps: 23.822
    heading_deg: 289.326
  target:
    north_m: 537.16
    east_m: -1531.63
    alt_m: 164.46
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 475.03
    east_m: 917.02
    alt_m: 165.21
    airspeed_mps: 22.516
    heading_deg: 244.913
  target:
    north_m: -640.85
    east_m: -1466.48
    alt_m: 165.21
  sensors:
  - radar
  - adsb
