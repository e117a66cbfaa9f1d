"""fisra-companion: FIS-based 3D collision avoidance for fixed-wing UAVs.

The package is a functional core (``fisra_companion.core``, ``fisra_companion.fis``)
with thin shells around it: the fast-time evaluator and CLI (``fisra``), the
companion service (``fisra-companion``) and the bundled SITL (``fisra_sitl``).
"""

__version__ = "0.1.0"
