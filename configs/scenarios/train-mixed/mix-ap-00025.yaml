format: fisra-scenario/1
name: mix-ap-00025
description: 'generated: head-on, radar+adsb vs avoids, conflict'
duration_s: 85.3
aircraft:
- id: uav1
  start:
    north_m: 397.58
    east_m: 827.41
    alt_m: 273.76
    airspeed_mps: 24.962
    heading_deg: 244.335
  target:
    north_m: -731.9
    east_m: -1523.16
    alt_m: 273.76
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: uav2
  start:
    north_m: -483.08
    east_m: -906.29
    alt_m: 285.92
    airspeed_mps: 29.289
    heading_deg: 63.983
  target:
    north_m: 597.1
    east_m: 1306.76
    alt_m: 285.92
  sensors:
  - radar
  - adsb
  adsb_out: false
  aircraft_profile: arduplane
