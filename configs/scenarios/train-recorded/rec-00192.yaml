# manoeuvring firefighting T71 (a52add) from calfire.json.gz
format: fisra-scenario/1
name: rec-00192
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -303.38
    east_m: 854.45
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 289.548
  target:
    north_m: 669.2
    east_m: -1884.72
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: T71
  track:
    file: rec-00192.csv
  avoidance: false
  adsb_out: true
