# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-ap-00088
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -34.38
    east_m: 1217.39
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 271.618
  target:
    north_m: 56.47
    east_m: -1999.2
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: N429DF
  track:
    file: rec-ap-00088.csv
  avoidance: false
  adsb_out: false
