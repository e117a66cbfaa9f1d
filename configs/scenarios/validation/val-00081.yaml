format: fisra-scenario/1
name: val-00081
description: 'generated: vertical, radar vs avoids+adsb-out, conflict'
duration_s: 86.4
aircraft:
- id: uav1
  start:
    north_m: -1058.88
    east_m: -157.2
    alt_m: 178.62
    airspeed_mps: 29.27
    heading_deg: 8.444
  target:
    north_m: 1648.7
    east_m: 244.76
    alt_m: 178.62
  sensors:
  - radar
- id: uav2
  start:
    north_m: -135.87
    east_m: 873.81
    alt_m: 60.0
    airspeed_mps: 24.782
    heading_deg: 279.878
  target:
    north_m: 256.84
    east_m: -1381.49
    alt_m: 280.6
  climb_max_mps: 2.55
  sensors:
  - adsb
