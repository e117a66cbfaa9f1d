# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-00050
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -74.66
    east_m: 1079.25
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 273.957
  target:
    north_m: 138.02
    east_m: -1995.23
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N429DF
  track:
    file: rec-00050.csv
  avoidance: false
  adsb_out: true
