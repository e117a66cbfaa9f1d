# manoeuvring firefighting T71 (a52add) from calfire.json.gz
format: fisra-scenario/1
name: rec-ap-00080
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -471.81
    east_m: -986.2
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 64.433
  target:
    north_m: 863.14
    east_m: 1804.16
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: T71
  track:
    file: rec-ap-00080.csv
  avoidance: false
  adsb_out: false
