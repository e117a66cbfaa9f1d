format: fisra-scenario/1
name: mix-00088
description: 'generated: vertical, radar vs avoids+adsb-out, conflict'
duration_s: 108.4
aircraft:
- id: uav1
  start:
    north_m: 1302.47
    east_m: -725.11
    alt_m: 191.36
    airspeed_mps: 29.76
    heading_deg: 150.895
  target:
    north_m: -1397.5
    east_m: 778.01
    alt_m: 191.36
  sensors:
  - radar
  adsb_out: false
- id: uav2
  start:
    north_m: -273.97
    east_m: -997.47
    alt_m: 282.6
    airspeed_mps: 20.1
    heading_deg: 77.877
  target:
    north_m: 254.68
    east_m: 1463.63
    alt_m: 133.76
  climb_max_mps: 1.44
  sensors:
  - radar
  - adsb
