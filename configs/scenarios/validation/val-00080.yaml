format: fisra-scenario/1
name: val-00080
description: 'generated: head-on, radar+adsb vs adsb-out, conflict'
duration_s: 91.0
aircraft:
- id: uav1
  start:
    north_m: -367.29
    east_m: -858.35
    alt_m: 180.07
    airspeed_mps: 22.688
    heading_deg: 66.834
  target:
    north_m: 649.52
    east_m: 1517.93
    alt_m: 180.07
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 470.45
    east_m: 908.59
    alt_m: 162.97
    airspeed_mps: 24.934
    heading_deg: 244.496
  target:
    north_m: -735.32
    east_m: -1618.85
    alt_m: 162.97
  sensors:
  - radar
  - adsb
  avoidance: false
