# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-00020
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 238.79
    east_m: 1195.91
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 258.708
  target:
    north_m: -391.61
    east_m: -1961.29
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N429DF
  track:
    file: rec-00020.csv
  avoidance: false
  adsb_out: true
