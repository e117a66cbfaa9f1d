# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-00143
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -493.49
    east_m: 970.32
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 296.957
  target:
    north_m: 906.66
    east_m: -1782.69
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N429DF
  track:
    file: rec-00143.csv
  avoidance: false
  adsb_out: false
