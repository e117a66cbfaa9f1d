# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-ap-00053
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 893.45
    east_m: -42.31
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 177.289
  target:
    north_m: -1997.76
    east_m: 94.6
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: N429DF
  track:
    file: rec-ap-00053.csv
  avoidance: false
  adsb_out: true
