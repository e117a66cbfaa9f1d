# A head-on in a 10 m/s crosswind (from the west): the UAV, with ADS-B In and
# radar, meets a UAV that does not avoid. Both track their courses north and
# south with a 24 degree crab; without avoidance they collide in the middle.
format: fisra-scenario/1
name: crosswind-head-on
duration_s: 150
origin: {lat_deg: -35.363262, lon_deg: 149.165237, alt_m: 584}
wind: {speed_mps: 10, from_deg: 270}
aircraft:
  - id: uav1
    start: {north_m: 0, east_m: 0, alt_m: 300, airspeed_mps: 25, heading_deg: 0}
    target: {north_m: 4000, east_m: 0, alt_m: 300}
    sensors: [radar, adsb]
  - id: uav2
    start: {north_m: 4000, east_m: 0, alt_m: 300, airspeed_mps: 25, heading_deg: 180}
    target: {north_m: 0, east_m: 0, alt_m: 300}
    avoidance: false
