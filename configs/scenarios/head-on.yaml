format: fisra-scenario/1
name: head-on
description: 'Two equipped UAVs head-on, same height, 4 km apart. Cooperative: radar and ADS-B.'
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
    north_m: 4000.0
    east_m: -0.0
    alt_m: 300
    airspeed_mps: 25
    heading_deg: 180
  target:
    north_m: 0.0
    east_m: 0.0
    alt_m: 300
  sensors:
  - radar
  - adsb
