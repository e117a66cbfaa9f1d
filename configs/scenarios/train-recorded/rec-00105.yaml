# manoeuvring firefighting AA460 (a4e704) from calfire.json.gz
format: fisra-scenario/1
name: rec-00105
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -751.98
    east_m: -694.61
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 42.729
  target:
    north_m: 1469.14
    east_m: 1357.06
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: AA460
  track:
    file: rec-00105.csv
  avoidance: false
  adsb_out: false
