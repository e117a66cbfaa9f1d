# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-ap-00034
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -401.63
    east_m: -739.85
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 61.505
  target:
    north_m: 954.17
    east_m: 1757.71
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: N429DF
  track:
    file: rec-ap-00034.csv
  avoidance: false
  adsb_out: true
