format: fisra-scenario/1
name: val-00068
description: 'generated: head-on, adsb-only, conflict'
duration_s: 95.9
aircraft:
- id: uav1
  start:
    north_m: 880.62
    east_m: -278.81
    alt_m: 181.21
    airspeed_mps: 19.931
    heading_deg: 162.432
  target:
    north_m: -1524.49
    east_m: 482.66
    alt_m: 181.21
  sensors:
  - adsb
- id: uav2
  start:
    north_m: -1175.08
    east_m: 315.77
    alt_m: 178.84
    airspeed_mps: 27.372
    heading_deg: 347.506
  target:
    north_m: 1958.43
    east_m: -378.57
    alt_m: 178.84
  sensors:
  - adsb
