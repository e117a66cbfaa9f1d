"""Command-line shells. All I/O of the project happens here and in the service."""
