# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-ap-00042
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -885.9
    east_m: 183.53
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 348.296
  target:
    north_m: 1958.42
    east_m: -405.72
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: N429DF
  track:
    file: rec-ap-00042.csv
  avoidance: false
  adsb_out: true
