# manoeuvring firefighting T82 (a5035e) from calfire.json.gz
format: fisra-scenario/1
name: rec-00230
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 1061.61
    east_m: 239.14
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 192.695
  target:
    north_m: -1951.11
    east_m: -439.52
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: T82
  track:
    file: rec-00230.csv
  avoidance: false
  adsb_out: true
