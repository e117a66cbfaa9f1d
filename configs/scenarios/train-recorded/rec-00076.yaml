# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-00076
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 839.15
    east_m: 281.9
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 198.569
  target:
    north_m: -1895.88
    east_m: -636.89
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N429DF
  track:
    file: rec-00076.csv
  avoidance: false
  adsb_out: true
