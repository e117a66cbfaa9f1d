# manoeuvring firefighting T73 (a53d70) from calfire.json.gz
format: fisra-scenario/1
name: rec-ap-00000
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 541.65
    east_m: -746.61
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 125.96
  target:
    north_m: -1174.44
    east_m: 1618.85
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: T73
  track:
    file: rec-ap-00000.csv
  avoidance: false
  adsb_out: true
