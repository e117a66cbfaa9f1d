# manoeuvring firefighting T71 (a52add) from calfire.json.gz
format: fisra-scenario/1
name: rec-ap-00006
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 957.18
    east_m: 698.05
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 216.103
  target:
    north_m: -1615.93
    east_m: -1178.46
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: T71
  track:
    file: rec-ap-00006.csv
  avoidance: false
  adsb_out: false
