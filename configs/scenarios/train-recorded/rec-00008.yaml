# manoeuvring firefighting T72 (a53602) from calfire.json.gz
format: fisra-scenario/1
name: rec-00008
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -908.28
    east_m: -141.44
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 8.851
  target:
    north_m: 1976.18
    east_m: 307.73
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: T72
  track:
    file: rec-00008.csv
  avoidance: false
  adsb_out: true
