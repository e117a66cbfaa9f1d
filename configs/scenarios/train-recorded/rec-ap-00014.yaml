# manoeuvring firefighting T71 (a52add) from calfire.json.gz
format: fisra-scenario/1
name: rec-ap-00014
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -174.24
    east_m: 1078.38
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 279.179
  target:
    north_m: 319.02
    east_m: -1974.39
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: T71
  track:
    file: rec-ap-00014.csv
  avoidance: false
  adsb_out: false
