# manoeuvring firefighting T73 (a53d70) from calfire.json.gz
format: fisra-scenario/1
name: rec-00074
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 1298.84
    east_m: 94.08
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 184.143
  target:
    north_m: -1994.77
    east_m: -144.48
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: T73
  track:
    file: rec-00074.csv
  avoidance: false
  adsb_out: false
