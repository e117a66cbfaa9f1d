format: fisra-scenario/1
name: val-00065
description: 'generated: crossing, radar-only, conflict'
duration_s: 85.3
aircraft:
- id: uav1
  start:
    north_m: 688.06
    east_m: 326.94
    alt_m: 195.11
    airspeed_mps: 19.894
    heading_deg: 205.415
  target:
    north_m: -1563.44
    east_m: -742.88
    alt_m: 195.11
  sensors:
  - radar
- id: uav2
  start:
    north_m: 483.02
    east_m: 639.56
    alt_m: 181.66
    airspeed_mps: 18.604
    heading_deg: 234.543
  target:
    north_m: -540.22
    east_m: -797.27
    alt_m: 181.66
  sensors:
  - radar
