# The paper's encounter (§3): two UAVs fly head-on toward each other's start.
# Without collision avoidance they collide in the middle.
format: fisra-scenario/1
name: paper-head-on
duration_s: 150
origin: {lat_deg: -35.363262, lon_deg: 149.165237, alt_m: 584}
aircraft:
  - id: uav1
    start: {north_m: 0, east_m: 0, alt_m: 300, airspeed_mps: 25, heading_deg: 0}
    target: {north_m: 4000, east_m: 0, alt_m: 300}
    avoidance: true
  - id: uav2
    start: {north_m: 4000, east_m: 0, alt_m: 300, airspeed_mps: 25, heading_deg: 180}
    target: {north_m: 0, east_m: 0, alt_m: 300}
    avoidance: true
