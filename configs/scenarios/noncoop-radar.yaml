format: fisra-scenario/1
name: noncoop-radar
description: An equipped, radar-only UAV meets a non-cooperative intruder (no ADS-B out, no avoidance) crossing from its right.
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
- id: intruder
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
  avoidance: false
  adsb_out: false
