# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-ap-00031
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 208.84
    east_m: -981.93
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 102.007
  target:
    north_m: -416.06
    east_m: 1956.24
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: N429DF
  track:
    file: rec-ap-00031.csv
  avoidance: false
  adsb_out: true
