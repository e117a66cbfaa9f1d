format: fisra-scenario/1
name: mix-00060
description: 'generated: head-on, radar+adsb vs avoids+adsb-out, conflict'
duration_s: 101.5
aircraft:
- id: uav1
  start:
    north_m: 49.27
    east_m: 968.6
    alt_m: 145.0
    airspeed_mps: 18.875
    heading_deg: 267.088
  target:
    north_m: -56.8
    east_m: -1116.48
    alt_m: 145.0
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -235.14
    east_m: -989.92
    alt_m: 123.28
    airspeed_mps: 19.868
    heading_deg: 79.912
  target:
    north_m: 243.4
    east_m: 1699.72
    alt_m: 123.28
  sensors:
  - radar
