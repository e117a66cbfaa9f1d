# straight calibration CALIBRA (39b415) from toulouse.json.gz
format: fisra-scenario/1
name: recorded-dark-late-climb
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -223.16
    east_m: -1123.71
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 78.768
  target:
    north_m: 389.58
    east_m: 1961.69
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: CALIBRA
  track:
    file: recorded-dark-late-climb.csv
  avoidance: false
  adsb_out: false
