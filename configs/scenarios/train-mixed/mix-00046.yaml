format: fisra-scenario/1
name: mix-00046
description: 'generated: crossing, adsb vs adsb-out, conflict'
duration_s: 90.9
aircraft:
- id: uav1
  start:
    north_m: -692.61
    east_m: -568.36
    alt_m: 174.56
    airspeed_mps: 22.807
    heading_deg: 39.373
  target:
    north_m: 845.41
    east_m: 693.75
    alt_m: 174.56
  sensors:
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: -876.68
    east_m: 490.19
    alt_m: 150.39
    airspeed_mps: 27.406
    heading_deg: 331.172
  target:
    north_m: 915.03
    east_m: -495.94
    alt_m: 150.39
  sensors:
  - adsb
  avoidance: false
