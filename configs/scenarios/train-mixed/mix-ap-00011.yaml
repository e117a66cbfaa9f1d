format: fisra-scenario/1
name: mix-ap-00011
description: 'generated: crossing, adsb vs dark, conflict'
duration_s: 104.3
aircraft:
- id: uav1
  start:
    north_m: -1153.24
    east_m: 708.15
    alt_m: 155.41
    airspeed_mps: 27.58
    heading_deg: 328.448
  target:
    north_m: 1510.61
    east_m: -927.6
    alt_m: 155.41
  sensors:
  - adsb
  adsb_out: false
  aircraft_profile: arduplane
- id: uav2
  start:
    north_m: 799.66
    east_m: 904.56
    alt_m: 148.67
    airspeed_mps: 25.533
    heading_deg: 230.109
  target:
    north_m: -946.9
    east_m: -1184.97
    alt_m: 148.67
  sensors:
  - adsb
  avoidance: false
  adsb_out: false
