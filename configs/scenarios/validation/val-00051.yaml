format: fisra-scenario/1
name: val-00051
description: 'generated: vertical, radar+adsb vs avoids+adsb-out, conflict'
duration_s: 100.2
aircraft:
- id: uav1
  start:
    north_m: 644.69
    east_m: -763.55
    alt_m: 180.26
    airspeed_mps: 21.145
    heading_deg: 130.176
  target:
    north_m: -666.65
    east_m: 789.55
    alt_m: 180.26
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -1115.77
    east_m: -223.42
    alt_m: 315.56
    airspeed_mps: 24.839
    heading_deg: 13.996
  target:
    north_m: 1704.67
    east_m: 479.6
    alt_m: 102.41
  climb_max_mps: 1.946
  sensors:
  - radar
  - adsb
