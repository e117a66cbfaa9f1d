format: fisra-scenario/1
name: mix-ap-00034
description: 'generated: converging, adsb vs adsb-out/avoids+adsb-out, conflict'
duration_s: 99.7
aircraft:
- id: uav1
  start:
    north_m: 852.71
    east_m: -1008.36
    alt_m: 251.51
    airspeed_mps: 28.294
    heading_deg: 130.22
  target:
    north_m: -1272.81
    east_m: 1505.03
    alt_m: 251.51
  sensors:
  - adsb
  aircraft_profile: arduplane
- id: uav2
  start:
    north_m: 885.95
    east_m: 2022.19
    alt_m: 259.15
    airspeed_mps: 46.613
    heading_deg: 246.342
  target:
    north_m: -526.65
    east_m: -1202.2
    alt_m: 259.15
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  - adsb
  avoidance: false
- id: uav3
  start:
    north_m: -955.41
    east_m: -174.25
    alt_m: 244.25
    airspeed_mps: 19.767
    heading_deg: 10.337
  target:
    north_m: 1410.35
    east_m: 257.27
    alt_m: 244.25
  sensors:
  - radar
  aircraft_profile: arduplane
