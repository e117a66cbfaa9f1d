format: fisra-scenario/1
name: val-00060
description: 'generated: crossing, radar+adsb vs avoids, conflict'
duration_s: 96.5
aircraft:
- id: uav1
  start:
    north_m: 952.64
    east_m: 442.45
    alt_m: 143.25
    airspeed_mps: 25.074
    heading_deg: 204.912
  target:
    north_m: -990.44
    east_m: -460.0
    alt_m: 143.25
  sensors:
  - radar
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: -945.52
    east_m: 248.23
    alt_m: 142.92
    airspeed_mps: 21.047
    heading_deg: 351.769
  target:
    north_m: 1002.75
    east_m: -33.59
    alt_m: 142.92
  sensors:
  - radar
  - adsb
  adsb_out: false
