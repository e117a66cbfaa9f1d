# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-00118
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 1069.33
    east_m: -451.56
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 157.107
  target:
    north_m: -1842.46
    east_m: 778.04
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N429DF
  track:
    file: rec-00118.csv
  avoidance: false
  adsb_out: true
