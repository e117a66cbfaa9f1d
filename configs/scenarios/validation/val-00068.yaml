format: fisra-scenario/1
name: val-00068
description: 'generated: crossing, radar+adsb vs avoids, conflict'
duration_s: 85.2
aircraft:
- id: uav1
  start:
    north_m: -991.16
    east_m: -265.17
    alt_m: 240.06
    airspeed_mps: 28.888
    heading_deg: 14.978
  target:
    north_m: 1522.93
    east_m: 407.44
    alt_m: 240.06
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 758.94
    east_m: -233.23
    alt_m: 245.64
    airspeed_mps: 22.247
    heading_deg: 163.254
  target:
    north_m: -1078.61
    east_m: 319.68
    alt_m: 245.64
  sensors:
  - radar
  - adsb
  adsb_out: false
