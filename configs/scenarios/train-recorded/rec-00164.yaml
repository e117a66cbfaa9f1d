# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-00164
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 682.95
    east_m: -529.38
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 142.219
  target:
    north_m: -1580.73
    east_m: 1225.28
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N429DF
  track:
    file: rec-00164.csv
  avoidance: false
  adsb_out: true
