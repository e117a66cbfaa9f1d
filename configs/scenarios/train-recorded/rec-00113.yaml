# manoeuvring firefighting AA460 (a4e704) from calfire.json.gz
format: fisra-scenario/1
name: rec-00113
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 709.47
    east_m: 496.38
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 214.978
  target:
    north_m: -1638.74
    east_m: -1146.54
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: AA460
  track:
    file: rec-00113.csv
  avoidance: false
  adsb_out: true
