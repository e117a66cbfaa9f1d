"""Service configuration (``--config FILE``, YAML). Every key is optional; see
docs/config.md for the reference. Unknown keys are errors."""

from __future__ import annotations

from dataclasses import dataclass, fields
from functools import cached_property
from pathlib import Path

from fisra_companion.core.detection import DETECTORS
from fisra_companion.core.sensing import RadarConfig
from fisra_companion.core.units import DEG
from fisra_companion.core.wellclear import WellClear
from fisra_companion.decision.config import ESCAPES, FIS_REFERENCES, AvoidanceConfig
from fisra_companion.formats.schema import Node, load_yaml
from fisra_companion.service.receivers import parse_source


@dataclass(frozen=True)
class ServiceConfig:
    thresholds: str = "paper"  # detection thresholds (fisra_companion.core.detection)
    escape: str = "vertical"  # vertical | none: the FIS's vertical escape (docs/avoidance.md)
    # The well-clear layer (core.wellclear, docs/avoidance.md): ASTM F3442's 2000 ft and
    # 250 ft, resolved from a corrective alert within well_clear_alert_s; false: RAs only.
    well_clear: bool = True
    well_clear_alert_s: float = 55.0
    # The FIS's own command flies the well-clear resolution wherever it keeps well clear.
    well_clear_fis_first: bool = WellClear.fis_first
    # Its resolution starts once asked for in M of the last N decision cycles.
    well_clear_onset_m: int = WellClear.onset_m
    well_clear_onset_n: int = WellClear.onset_n
    # Both layers: the FIS's own command wherever it is predicted to resolve; an escape
    # only until it is again (implies well_clear_fis_first; docs/avoidance.md).
    fis_first: bool = AvoidanceConfig.fis_first
    # What the FIS's heading and height changes are offsets from: desired | state.
    fis_reference: str = AvoidanceConfig.fis_reference
    decision_rate_hz: float = 10.0  # decision cycle, in vehicle time
    profile: str = "arduplane"  # arduplane | px4
    command_rate_hz: float = 5.0  # most commands per second per kind
    resend_s: float = 1.0  # resend an unchanged command this often (keep-alive)
    min_heading_change_deg: float = 2.0  # send a new heading only when it changed this much
    min_altitude_change_m: float = 3.0
    min_speed_change_mps: float = 0.5
    command_retries: int = 3  # consecutive refusals before reporting and backing off
    ack_timeout_s: float = 1.5
    clear_s: float = 3.0  # RA-free time before clear of conflict
    smoothing_s: float = 1.0
    min_alt_m: float = 30.0  # a floor not to cross [m above home]; see min_alt_margin_m
    min_alt_margin_m: float = 10.0  # altitudes are commanded at least this far above min_alt_m
    mode_timeout_s: float = 2.0  # a requested mode not shown by HEARTBEAT this long: ask again
    v_min_mps: float = 15.0  # the aircraft's limits (commands are clamped inside)
    v_max_mps: float = 35.0
    climb_max_mps: float = 8.0
    # 43002's param3: the lateral acceleration that bounds ArduPlane's bank in GUIDED,
    # atan(a / g) (9.81: 45 degrees; ArduPlane takes at least 0.05, which never turns).
    lateral_accel_mps2: float = 9.81
    track_timeout_s: float = 5.0  # a track not updated for this long is dropped
    max_tracks: int = 1000
    adsb_max_age_s: float = 10.0  # ADS-B reports older than this (tslc) are ignored
    radar_alpha: float = RadarConfig.alpha  # alpha-beta filter of radar tracks
    radar_beta: float = RadarConfig.beta
    # The radar's view, to know which tracks it cannot be expected to see (SPEC §5).
    radar_range_m: float = RadarConfig.range_m
    radar_azimuth_deg: float = 60.0  # half-width about the nose (RadarConfig, in degrees)
    radar_elevation_deg: float = 30.0
    radar_coast_s: float = RadarConfig.coast_out_of_view_s  # a track out of view is kept this long
    # The radar's measurement, for fast time and the SITL, which simulate it (``fisra eval
    # --config``); the service keeps a slow radar's tracks three scans at least.
    radar_update_period_s: float = RadarConfig.update_period_s  # 0: every decision cycle
    radar_p_detect: float = RadarConfig.p_detect
    radar_range_noise_m: float = RadarConfig.range_noise_m
    radar_angle_noise_deg: float = 0.0
    telemetry_timeout_s: float = 2.0  # ownship silent this long (wall): stop commanding
    stats_period_s: float = 60.0  # a "stats" event in the --log file this often (wall)
    stream_silent_s: float = 5.0  # warn when a requested stream stays silent this long
    target_system: int = 0  # 0: the first autopilot heard
    target_component: int = 0
    component_id: int = 196  # MAV_COMP_ID_OBSTACLE_AVOIDANCE
    own_icao: int = -1  # ADS-B reports with this address are the ownship's (ignored)
    retake_after_override: bool = (
        False  # re-take control in the same conflict after the pilot took it
    )
    # Local traffic receivers besides ADSB_VEHICLE: beast://HOST[:30005], sbs://HOST[:30003],
    # gdl90://[ADDR][:4000] (docs/receivers.md).
    receivers: tuple[str, ...] = ()
    guided_mode: int = 15  # ArduPlane GUIDED
    px4_offboard_mode: int = 6 << 16  # PX4 custom mode (HEARTBEAT encoding): main mode OFFBOARD

    @property
    def well_clear_config(self) -> WellClear:
        return WellClear(
            enabled=self.well_clear,
            alert_s=self.well_clear_alert_s,
            fis_first=self.well_clear_fis_first,
            onset_m=self.well_clear_onset_m,
            onset_n=self.well_clear_onset_n,
        )

    @cached_property  # read for every radar message: built once
    def radar(self) -> RadarConfig:
        return RadarConfig(range_m=self.radar_range_m, azimuth_max_rad=self.radar_azimuth_deg * DEG,
                           elevation_max_rad=self.radar_elevation_deg * DEG,
                           alpha=self.radar_alpha, beta=self.radar_beta,
                           coast_out_of_view_s=self.radar_coast_s,
                           update_period_s=self.radar_update_period_s, p_detect=self.radar_p_detect,
                           range_noise_m=self.radar_range_noise_m,
                           angle_noise_rad=self.radar_angle_noise_deg * DEG)  # fmt: skip


_CHOICES = {
    "thresholds": sorted(DETECTORS),
    "profile": ["arduplane", "px4"],
    "escape": list(ESCAPES),
    "fis_reference": list(FIS_REFERENCES),
}


def load_config(path: str | Path | None) -> ServiceConfig:
    if path is None:
        return ServiceConfig()
    root = load_yaml(path)
    if root.value is None:
        return ServiceConfig()
    names = {f.name: f for f in fields(ServiceConfig)}
    root.mapping(set(names))
    values = {}
    for key, node in root.items():
        default = names[key].default
        values[key] = _value(node, key, default)
    cfg = ServiceConfig(**values)
    if cfg.well_clear_onset_m > cfg.well_clear_onset_n:
        key = "well_clear_onset_m" if "well_clear_onset_m" in values else "well_clear_onset_n"
        raise root.get(key).error(f"expected well_clear_onset_m ({cfg.well_clear_onset_m}) at most "
                                  f"well_clear_onset_n ({cfg.well_clear_onset_n})")  # fmt: skip
    return cfg


def _value(node: Node, key: str, default):
    if key == "receivers":
        out = []
        for item in node.list():
            try:
                out.append(str(parse_source(item.string())))
            except ValueError as exc:
                raise item.error(str(exc)) from None
        return tuple(out)
    if key in _CHOICES:
        return node.string(_CHOICES[key])
    if isinstance(default, bool):
        return node.boolean()
    if key.startswith("well_clear_onset_"):
        return node.integer(minimum=1, maximum=16)
    if isinstance(default, int):
        return node.integer(minimum=-1 if key == "own_icao" else 0)
    if isinstance(default, float):
        value = node.number(minimum=0.0)
        if key == "radar_p_detect" and value > 1.0:
            raise node.error(f"expected a probability in [0, 1], got {value}")
        if key == "lateral_accel_mps2" and value < 1.0:
            raise node.error(f"expected at least 1 m/s^2 (a bank of 6 degrees), got {value}")
        return value
    return node.string()
