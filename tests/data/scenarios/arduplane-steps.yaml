# The start of the ArduPlane step recording (tests/data/reference/arduplane-steps.tlog):
# cruising north at 22 m/s, 200.6 m above home, where the companion switched to GUIDED.
format: fisra-scenario/1
name: arduplane-steps
duration_s: 330
origin: {lat_deg: -35.363261, lon_deg: 149.165230, alt_m: 584}
aircraft:
  - id: uav
    start: {north_m: 0, east_m: 0, alt_m: 200.6, airspeed_mps: 22, heading_deg: 0}
    target: {north_m: 50000, east_m: 0, alt_m: 200.6}
    sensors: [adsb]
