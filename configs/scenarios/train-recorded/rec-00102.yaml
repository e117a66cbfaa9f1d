# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-00102
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -373.0
    east_m: 878.32
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 293.01
  target:
    north_m: 781.78
    east_m: -1840.87
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N429DF
  track:
    file: rec-00102.csv
  avoidance: false
  adsb_out: false
