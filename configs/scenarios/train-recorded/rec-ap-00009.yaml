# manoeuvring firefighting T73 (a53d70) from calfire.json.gz
format: fisra-scenario/1
name: rec-ap-00009
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -851.1
    east_m: 477.24
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 330.719
  target:
    north_m: 1744.46
    east_m: -978.19
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: T73
  track:
    file: rec-ap-00009.csv
  avoidance: false
  adsb_out: true
