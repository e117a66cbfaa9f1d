# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-00158
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -111.26
    east_m: 957.06
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 276.631
  target:
    north_m: 230.94
    east_m: -1986.62
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N429DF
  track:
    file: rec-00158.csv
  avoidance: false
  adsb_out: false
