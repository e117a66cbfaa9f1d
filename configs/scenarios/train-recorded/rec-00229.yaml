# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-00229
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 751.74
    east_m: -444.7
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 149.393
  target:
    north_m: -1721.36
    east_m: 1018.29
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N429DF
  track:
    file: rec-00229.csv
  avoidance: false
  adsb_out: true
