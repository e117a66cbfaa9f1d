format: fisra-scenario/1
name: mix-00097
description: 'generated: overtaking, radar+adsb vs avoids, conflict'
duration_s: 99.7
aircraft:
- id: uav1
  start:
    north_m: 205.42
    east_m: -924.96
    alt_m: 162.75
    airspeed_mps: 19.127
    heading_deg: 102.521
  target:
    north_m: -237.07
    east_m: 1067.49
    alt_m: 162.75
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 481.88
    east_m: -1353.71
    alt_m: 164.2
    airspeed_mps: 31.988
    heading_deg: 110.396
  target:
    north_m: -575.19
    east_m: 1489.21
    alt_m: 164.2
  sensors:
  - adsb
  adsb_out: false
