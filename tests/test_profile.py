"""The autopilot profile's mode state machine, driven as the service drives it: one
``update`` per decision with the HEARTBEAT's mode, real pymavlink messages out."""

from __future__ import annotations

from pymavlink.dialects.v20 import ardupilotmega as mav

from fisra_companion.service.config import ServiceConfig
from fisra_companion.service.profiles import Profile, Resolution

AUTO, GUIDED, LOITER = 10, 15, 12
RES = Resolution(0.5, 320.0, 24.0)


def arduplane():
    sent, events = [], []
    profile = Profile(ServiceConfig(), sent.append, lambda: (1, 1),
                      lambda event, *a, **k: events.append(event))  # fmt: skip
    return profile, sent, events


def modes_asked(sent) -> list[int]:
    return [int(m.param2) for m in sent if getattr(m, "command", None) == mav.MAV_CMD_DO_SET_MODE]


def in_control(profile, t=0.0):
    """An RA from AUTO, GUIDED shown: the profile is commanding."""
    profile.update(True, RES, AUTO, t)
    profile.update(True, RES, GUIDED, t + 0.2)
    assert profile.state == "active"


def test_a_new_ra_during_the_restore_is_not_a_pilot_override():
    """Clear, the restore to AUTO asked; a new RA 0.4 s later while the HEARTBEAT still
    shows GUIDED; then AUTO shows (the restore took effect): the profile asks for GUIDED
    again and commands once it shows, and nobody is told of a pilot override. (A
    crosswind head-on was flown hands off into an NMAC this way.)"""
    profile, sent, events = arduplane()
    in_control(profile)
    profile.update(False, RES, GUIDED, 5.0)
    assert profile.state == "restoring" and modes_asked(sent)[-1] == AUTO
    profile.update(True, RES, GUIDED, 5.4)
    profile.update(True, RES, AUTO, 5.6)
    assert "override" not in events, events
    assert profile.state == "taking" and modes_asked(sent)[-1] == GUIDED
    n = len(sent)
    profile.update(True, RES, GUIDED, 6.0)
    profile.update(True, RES, GUIDED, 6.2)
    assert profile.state == "active"
    kinds = {m.command for m in sent[n:]}
    assert (
        mav.MAV_CMD_GUIDED_CHANGE_HEADING in kinds and mav.MAV_CMD_GUIDED_CHANGE_ALTITUDE in kinds
    )


def test_the_pilot_still_overrides_after_a_restore():
    """The restore shown, a new RA taken: a later change to AUTO is the pilot's; and in
    the restore's window a change to another mode is the pilot's too."""
    profile, _, events = arduplane()
    in_control(profile)
    profile.update(False, RES, GUIDED, 5.0)
    profile.update(False, RES, AUTO, 5.5)
    assert profile.state == "idle" and events[-1] == "restored"
    in_control(profile, 6.0)
    profile.update(True, RES, AUTO, 7.0)
    assert profile.state == "overridden" and events[-1] == "override"

    profile, _, events = arduplane()
    in_control(profile)
    profile.update(False, RES, GUIDED, 5.0)
    profile.update(True, RES, GUIDED, 5.4)
    profile.update(True, RES, GUIDED, 5.5)
    profile.update(True, RES, LOITER, 5.6)
    assert profile.state == "overridden" and events[-1] == "override"


def test_a_pilot_override_without_a_restore_stands():
    profile, sent, events = arduplane()
    in_control(profile)
    n = len(sent)
    profile.update(True, RES, AUTO, 3.0)
    assert profile.state == "overridden" and events[-1] == "override"
    profile.update(True, RES, AUTO, 4.0)
    assert not modes_asked(sent[n:]), "took control back from the pilot"
