format: fisra-scenario/1
name: converging-4
description: 'Four equipped UAVs converge on one point from 90 deg apart. Cooperative: radar and ADS-B.'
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
    alt_m: 300
    airspeed_mps: 25
    heading_deg: 90
  target:
    north_m: 2000.0
    east_m: 2000.0
    alt_m: 300
  sensors:
  - radar
  - adsb
- id: uav3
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
- id: uav4
  start:
    north_m: 2000.0
    east_m: 2000.0
    alt_m: 300
    airspeed_mps: 25
    heading_deg: 270
  target:
    north_m: 2000.0
    east_m: -2000.0
    alt_m: 300
  sensors:
  - radar
  - adsb
