# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-ap-00023
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -1002.69
    east_m: -263.99
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 14.75
  target:
    north_m: 1934.09
    east_m: 509.21
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: N429DF
  track:
    file: rec-ap-00023.csv
  avoidance: false
  adsb_out: true
