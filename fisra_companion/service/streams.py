"""Stream negotiation with the autopilot, one message at a time.

Each wanted message is asked for with SET_MESSAGE_INTERVAL, and the next only
once the previous is answered (COMMAND_ACK says which command it answers, not
which message, so one at a time is how an answer is matched to its request)
or ACK_TIMEOUT_S has passed. A message that is refused or not answered falls
back, alone, to REQUEST_DATA_STREAM for the group that carries it; one that
no group carries (ArduPlane refuses OBSTACLE_DISTANCE_3D, which it does not
stream) is logged once and changes nothing else.
"""

from __future__ import annotations

import logging
from collections import deque
from collections.abc import Callable

from pymavlink.dialects.v20 import ardupilotmega as mav

log = logging.getLogger("fisra_companion.service")

INTERVALS_US = {"GLOBAL_POSITION_INT": 100_000, "ATTITUDE": 100_000, "VFR_HUD": 250_000,
                "NAV_CONTROLLER_OUTPUT": 250_000, "ADSB_VEHICLE": 500_000,
                "OBSTACLE_DISTANCE_3D": 100_000}  # fmt: skip
MSG_IDS = {"GLOBAL_POSITION_INT": 33, "ATTITUDE": 30, "VFR_HUD": 74, "NAV_CONTROLLER_OUTPUT": 62,
           "ADSB_VEHICLE": 246, "OBSTACLE_DISTANCE_3D": 11037}  # fmt: skip
# The REQUEST_DATA_STREAM group of each, as ArduPilot groups them; None: no group
# carries it (traffic is forwarded unasked, or not at all).
GROUPS = {"GLOBAL_POSITION_INT": mav.MAV_DATA_STREAM_POSITION,
          "ATTITUDE": mav.MAV_DATA_STREAM_EXTRA1, "VFR_HUD": mav.MAV_DATA_STREAM_EXTRA2,
          "NAV_CONTROLLER_OUTPUT": mav.MAV_DATA_STREAM_EXTENDED_STATUS,
          "ADSB_VEHICLE": None, "OBSTACLE_DISTANCE_3D": None}  # fmt: skip
ACK_TIMEOUT_S = 1.0
GROUP_RATE_HZ = 10


class Streams:
    """The negotiation's state. ``send`` takes a MAVLink message to the autopilot;
    ``target`` gives (system, component). Times are the caller's clock [s]."""

    def __init__(self, send: Callable, target: Callable[[], tuple[int, int]]):
        self.send, self.target = send, target
        self.queue: deque[str] = deque()
        self.current: tuple[str, float] | None = None
        self.result: dict[str, str] = {}  # name -> accepted | refused | no answer
        self.started_at: float | None = None

    @property
    def done(self) -> bool:
        return self.started_at is not None and self.current is None and not self.queue

    def start(self, now: float) -> None:
        self.started_at = now
        self.queue.extend(INTERVALS_US)
        self._next(now)

    def on_ack(self, result: int, now: float) -> None:
        """A COMMAND_ACK for SET_MESSAGE_INTERVAL: it answers the request in flight."""
        if self.current is None:
            return  # late, after a timeout moved on: the message's own arrival tells
        self._settle("accepted" if result == mav.MAV_RESULT_ACCEPTED else "refused", now)

    def tick(self, now: float) -> None:
        if self.current is not None and now - self.current[1] > ACK_TIMEOUT_S:
            self._settle("no answer", now)

    def _settle(self, outcome: str, now: float) -> None:
        name = self.current[0]
        self.current = None
        self.result[name] = outcome
        if outcome != "accepted":
            self._fall_back(name, outcome)
        self._next(now)

    def _next(self, now: float) -> None:
        if self.queue:
            name = self.queue.popleft()
            self.current = (name, now)
            self.send(mav.MAVLink_command_long_message(*self.target(), mav.MAV_CMD_SET_MESSAGE_INTERVAL,
                                                       0, MSG_IDS[name], INTERVALS_US[name], 0, 0, 0, 0, 0))  # fmt: skip

    def _fall_back(self, name: str, outcome: str) -> None:
        group = GROUPS[name]
        if group is None:
            log.warning(
                "SET_MESSAGE_INTERVAL %s: %s; the autopilot does not stream it", name, outcome
            )
            return
        log.warning("SET_MESSAGE_INTERVAL %s: %s; asking for its data stream group %d instead",
                    name, outcome, group)  # fmt: skip
        self.send(mav.MAVLink_request_data_stream_message(*self.target(), group, GROUP_RATE_HZ, 1))
