format: fisra-scenario/1
name: mix-00016
description: 'generated: crossing, radar vs avoids+adsb-out, conflict'
duration_s: 92.5
aircraft:
- id: uav1
  start:
    north_m: -625.01
    east_m: -706.62
    alt_m: 221.63
    airspeed_mps: 23.151
    heading_deg: 48.507
  target:
    north_m: 832.21
    east_m: 940.88
    alt_m: 221.63
  sensors:
  - radar
  adsb_out: false
- id: uav2
  start:
    north_m: -975.43
    east_m: -448.83
    alt_m: 242.48
    airspeed_mps: 28.751
    heading_deg: 24.944
  target:
    north_m: 1032.44
    east_m: 485.08
    alt_m: 242.48
  sensors:
  - radar
  - adsb
