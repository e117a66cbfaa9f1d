# manoeuvring firefighting T71 (a52add) from calfire.json.gz
format: fisra-scenario/1
name: rec-00073
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 393.74
    east_m: 1048.66
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 249.42
  target:
    north_m: -703.02
    east_m: -1872.37
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: T71
  track:
    file: rec-00073.csv
  avoidance: false
  adsb_out: false
