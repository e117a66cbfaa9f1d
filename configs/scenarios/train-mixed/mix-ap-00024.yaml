format: fisra-scenario/1
name: mix-ap-00024
description: 'generated: converging, radar+adsb vs adsb-out/avoids+adsb-out, conflict'
duration_s: 86.8
aircraft:
- id: uav1
  start:
    north_m: 871.26
    east_m: -41.07
    alt_m: 154.96
    airspeed_mps: 22.281
    heading_deg: 179.685
  target:
    north_m: -1903.38
    east_m: -25.84
    alt_m: 154.96
  sensors:
  - radar
  - adsb
  adsb_out: false
  aircraft_profile: arduplane
- id: uav2
  start:
    north_m: -396.07
    east_m: 595.49
    alt_m: 148.86
    airspeed_mps: 18.708
    heading_deg: 302.124
  target:
    north_m: 730.64
    east_m: -1199.0
    alt_m: 148.86
  sensors:
  - adsb
  aircraft_profile: arduplane
- id: uav3
  start:
    north_m: -309.93
    east_m: -741.16
    alt_m: 155.37
    airspeed_mps: 20.635
    heading_deg: 67.648
  target:
    north_m: 715.05
    east_m: 1751.6
    alt_m: 155.37
  sensors:
  - adsb
  avoidance: false
