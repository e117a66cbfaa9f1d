format: fisra-scenario/1
name: val-00026
description: 'generated: head-on, cooperative, conflict'
duration_s: 85.6
aircraft:
- id: uav1
  start:
    north_m: -731.58
    east_m: 296.33
    alt_m: 127.78
    airspeed_mps: 21.087
    heading_deg: 337.949
  target:
    north_m: 1367.09
    east_m: -553.74
    alt_m: 127.78
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 707.86
    east_m: -336.15
    alt_m: 146.88
    airspeed_mps: 21.271
    heading_deg: 160.371
  target:
    north_m: -1176.27
    east_m: 335.84
    alt_m: 146.88
  sensors:
  - radar
  - adsb
