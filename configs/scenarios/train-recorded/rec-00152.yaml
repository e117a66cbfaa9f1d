# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-00152
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 765.21
    east_m: 841.34
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 227.713
  target:
    north_m: -1345.68
    east_m: -1479.57
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N429DF
  track:
    file: rec-00152.csv
  avoidance: false
  adsb_out: true
