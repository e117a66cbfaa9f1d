format: fisra-scenario/1
name: mix-00056
description: 'generated: crossing, adsb vs avoids+adsb-out, conflict'
duration_s: 102.2
aircraft:
- id: uav1
  start:
    north_m: -822.83
    east_m: 602.77
    alt_m: 218.28
    airspeed_mps: 20.501
    heading_deg: 323.775
  target:
    north_m: 954.09
    east_m: -698.92
    alt_m: 218.28
  sensors:
  - adsb
- id: uav2
  start:
    north_m: -837.42
    east_m: -722.1
    alt_m: 216.9
    airspeed_mps: 20.014
    heading_deg: 44.414
  target:
    north_m: 996.3
    east_m: 1074.47
    alt_m: 216.9
  sensors:
  - radar
  - adsb
