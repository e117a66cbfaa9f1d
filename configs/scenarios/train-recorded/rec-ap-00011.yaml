# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-ap-00011
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 334.67
    east_m: 806.66
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 247.468
  target:
    north_m: -766.41
    east_m: -1847.33
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: N429DF
  track:
    file: rec-ap-00011.csv
  avoidance: false
  adsb_out: true
