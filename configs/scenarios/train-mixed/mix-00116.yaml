format: fisra-scenario/1
name: mix-00116
description: 'generated: crossing, adsb vs avoids+adsb-out, conflict'
duration_s: 88.6
aircraft:
- id: uav1
  start:
    north_m: -739.06
    east_m: 476.28
    alt_m: 234.98
    airspeed_mps: 23.256
    heading_deg: 327.201
  target:
    north_m: 1016.64
    east_m: -655.16
    alt_m: 234.98
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 864.56
    east_m: 295.26
    alt_m: 236.98
    airspeed_mps: 23.788
    heading_deg: 200.957
  target:
    north_m: -1526.66
    east_m: -620.57
    alt_m: 236.98
  sensors:
  - adsb
