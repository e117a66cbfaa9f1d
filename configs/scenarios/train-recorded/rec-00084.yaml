# manoeuvring firefighting T72 (a53602) from calfire.json.gz
format: fisra-scenario/1
name: rec-00084
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -937.33
    east_m: -469.35
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 26.598
  target:
    north_m: 1788.33
    east_m: 895.47
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: T72
  track:
    file: rec-00084.csv
  avoidance: false
  adsb_out: false
