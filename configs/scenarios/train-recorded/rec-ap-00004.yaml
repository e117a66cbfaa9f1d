# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-ap-00004
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -207.72
    east_m: 1133.72
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 280.382
  target:
    north_m: 360.44
    east_m: -1967.25
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: N429DF
  track:
    file: rec-ap-00004.csv
  avoidance: false
  adsb_out: false
