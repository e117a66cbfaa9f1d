# manoeuvring firefighting N425DF (a50e83) from calfire.json.gz
format: fisra-scenario/1
name: rec-00148
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 1163.26
    east_m: -557.76
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 154.383
  target:
    north_m: -1803.41
    east_m: 864.7
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N425DF
  track:
    file: rec-00148.csv
  avoidance: false
  adsb_out: true
