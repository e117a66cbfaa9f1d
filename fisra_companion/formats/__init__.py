"""File formats and where files are: scenarios (``fisra-scenario/1``), the
schema helpers and their ``FileFormatError``, DAIDALUS ``.daa``, trajectory
CSVs, the shipped configuration files, and folder arguments."""
