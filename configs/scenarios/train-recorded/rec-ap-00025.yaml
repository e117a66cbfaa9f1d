# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-ap-00025
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -950.23
    east_m: 78.57
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 355.273
  target:
    north_m: 1993.2
    east_m: -164.82
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: N429DF
  track:
    file: rec-ap-00025.csv
  avoidance: false
  adsb_out: true
