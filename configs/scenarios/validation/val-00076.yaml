format: fisra-scenario/1
name: val-00076
description: 'generated: crossing, cooperative, conflict'
duration_s: 85.5
aircraft:
- id: uav1
  start:
    north_m: 212.63
    east_m: -775.92
    alt_m: 255.82
    airspeed_mps: 21.34
    heading_deg: 105.324
  target:
    north_m: -444.48
    east_m: 1622.03
    alt_m: 255.82
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -378.79
    east_m: -735.78
    alt_m: 257.59
    airspeed_mps: 25.404
    heading_deg: 66.068
  target:
    north_m: 647.93
    east_m: 1577.62
    alt_m: 257.59
  sensors:
  - radar
  - adsb
