# manoeuvring firefighting T73 (a53d70) from calfire.json.gz
format: fisra-scenario/1
name: rec-ap-00024
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 265.49
    east_m: -903.27
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 106.379
  target:
    north_m: -563.98
    east_m: 1918.83
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: T73
  track:
    file: rec-ap-00024.csv
  avoidance: false
  adsb_out: false
