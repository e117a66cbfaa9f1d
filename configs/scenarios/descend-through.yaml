format: fisra-scenario/1
name: descend-through
description: 'UAV 2 descends through UAV 1''s level while crossing at 90 deg. Cooperative: radar and ADS-B.'
duration_s: 150
aircraft:
- id: uav1
  start:
    north_m: 0.0
    east_m: 0.0
    alt_m: 300
    airspeed_mps: 25
    heading_deg: 0
  target:
    north_m: 4000.0
    east_m: 0.0
    alt_m: 300
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 2000.0
    east_m: -2000.0
    alt_m: 420
    airspeed_mps: 25
    heading_deg: 90
  target:
    north_m: 2000.0
    east_m: 2000.0
    alt_m: 180
  climb_max_mps: 1.5
  sensors:
  - radar
  - adsb
