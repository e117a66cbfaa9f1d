# manoeuvring firefighting T72 (a53602) from calfire.json.gz
format: fisra-scenario/1
name: rec-00086
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -812.19
    east_m: -420.26
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 27.359
  target:
    north_m: 1776.29
    east_m: 919.12
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: T72
  track:
    file: rec-00086.csv
  avoidance: false
  adsb_out: true
