# manoeuvring firefighting T71 (a52add) from calfire.json.gz
format: fisra-scenario/1
name: rec-ap-00077
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -751.52
    east_m: -462.0
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 31.581
  target:
    north_m: 1703.79
    east_m: 1047.42
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: T71
  track:
    file: rec-ap-00077.csv
  avoidance: false
  adsb_out: false
