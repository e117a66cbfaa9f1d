# manoeuvring firefighting T71 (a52add) from calfire.json.gz
format: fisra-scenario/1
name: rec-ap-00091
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 613.17
    east_m: 878.94
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 235.099
  target:
    north_m: -1144.31
    east_m: -1640.29
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: T71
  track:
    file: rec-ap-00091.csv
  avoidance: false
  adsb_out: false
