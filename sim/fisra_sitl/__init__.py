"""fisra_sitl: the bundled pure-Python fixed-wing MAVLink SITL.

Its sources live under ``sim/`` in the repository and install as the
``fisra_sitl`` package. It reuses the dynamics, follower and sensing core of
``fisra_companion``; there is no second copy of the equations here.
"""
