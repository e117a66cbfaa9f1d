# manoeuvring firefighting T82 (a5035e) from calfire.json.gz
format: fisra-scenario/1
name: rec-ap-00007
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -891.03
    east_m: 308.4
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 340.909
  target:
    north_m: 1890.0
    east_m: -654.15
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: T82
  track:
    file: rec-ap-00007.csv
  avoidance: false
  adsb_out: true
