# manoeuvring firefighting T71 (a52add) from calfire.json.gz
format: fisra-scenario/1
name: rec-00124
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 788.55
    east_m: 886.13
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 228.335
  target:
    north_m: -1329.56
    east_m: -1494.08
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: T71
  track:
    file: rec-00124.csv
  avoidance: false
  adsb_out: true
