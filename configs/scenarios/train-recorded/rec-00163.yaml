# manoeuvring firefighting T82 (a5035e) from calfire.json.gz
format: fisra-scenario/1
name: rec-00163
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 795.83
    east_m: -627.62
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 141.739
  target:
    north_m: -1570.4
    east_m: 1238.49
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: T82
  track:
    file: rec-00163.csv
  avoidance: false
  adsb_out: true
