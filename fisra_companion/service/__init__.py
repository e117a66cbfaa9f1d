"""The companion service: a thin asyncio shell around the shared core.

transport (pymavlink) -> ownship estimator + traffic table -> decision
(``fisra_companion.decision.avoidance``) -> autopilot profile (command writer) ->
GCS reporter. See docs/service.md.
"""
