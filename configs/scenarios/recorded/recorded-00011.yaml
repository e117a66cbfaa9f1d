# straight calibration CALIBRA (39b415) from toulouse.json.gz
format: fisra-scenario/1
name: recorded-00011
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -835.03
    east_m: 406.44
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 334.046
  target:
    north_m: 1798.29
    east_m: -875.3
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: CALIBRA
  track:
    file: recorded-00011.csv
  avoidance: false
  adsb_out: true
