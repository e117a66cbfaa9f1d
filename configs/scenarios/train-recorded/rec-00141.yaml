# manoeuvring firefighting N425DF (a50e83) from calfire.json.gz
format: fisra-scenario/1
name: rec-00141
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 729.24
    east_m: -947.22
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 127.592
  target:
    north_m: -1220.06
    east_m: 1584.76
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N425DF
  track:
    file: rec-00141.csv
  avoidance: false
  adsb_out: true
