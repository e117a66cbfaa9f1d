# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-00223
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -501.09
    east_m: -932.73
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 61.754
  target:
    north_m: 946.52
    east_m: 1761.84
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N429DF
  track:
    file: rec-00223.csv
  avoidance: false
  adsb_out: true
