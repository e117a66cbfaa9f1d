format: fisra-scenario/1
name: val-00042
description: 'generated: crossing, noncooperative, conflict'
duration_s: 87.6
aircraft:
- id: uav1
  start:
    north_m: -781.63
    east_m: -177.51
    alt_m: 186.62
    airspeed_mps: 20.524
    heading_deg: 12.795
  target:
    north_m: 1365.28
    east_m: 310.06
    alt_m: 186.62
  sensors:
  - radar
- id: uav2
  start:
    north_m: 792.55
    east_m: -202.29
    alt_m: 188.97
    airspeed_mps: 21.068
    heading_deg: 170.572
  target:
    north_m: -1084.01
    east_m: 109.33
    alt_m: 188.97
  sensors:
  - radar
  avoidance: false
  adsb_out: false
