# manoeuvring firefighting T71 (a52add) from calfire.json.gz
format: fisra-scenario/1
name: rec-ap-00035
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -857.75
    east_m: -975.27
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 48.669
  target:
    north_m: 1320.83
    east_m: 1501.8
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: T71
  track:
    file: rec-ap-00035.csv
  avoidance: false
  adsb_out: false
