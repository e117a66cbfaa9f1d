# Head-on, then both must be back on their mission and reach their targets. 260 s: the
# mission slows to v_min near its target (eq. 19), and a resolution that repeats in the
# SITL can leave 40 s less than fast time does (CI: 169 m short at 200 s, release 20).
format: fisra-scenario/1
name: reach-target
duration_s: 260
aircraft:
  - id: uav1
    start: {north_m: 0, east_m: 0, alt_m: 200, airspeed_mps: 25, heading_deg: 0}
    target: {north_m: 2600, east_m: 0, alt_m: 200}
    sensors: [radar, adsb]
  - id: uav2
    start: {north_m: 2000, east_m: 0, alt_m: 200, airspeed_mps: 25, heading_deg: 180}
    target: {north_m: -600, east_m: 0, alt_m: 200}
    sensors: [radar, adsb]
