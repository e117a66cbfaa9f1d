# manoeuvring firefighting AA460 (a4e704) from calfire.json.gz
format: fisra-scenario/1
name: rec-00177
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -922.72
    east_m: 250.87
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 344.79
  target:
    north_m: 1929.94
    east_m: -524.71
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: AA460
  track:
    file: rec-00177.csv
  avoidance: false
  adsb_out: false
