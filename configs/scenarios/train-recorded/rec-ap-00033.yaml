# manoeuvring firefighting T71 (a52add) from calfire.json.gz
format: fisra-scenario/1
name: rec-ap-00033
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -629.79
    east_m: 702.57
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 311.874
  target:
    north_m: 1334.98
    east_m: -1489.24
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: T71
  track:
    file: rec-ap-00033.csv
  avoidance: false
  adsb_out: false
