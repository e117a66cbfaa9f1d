# fisra-companion config for a FIS file trained FIS-first (fisra train --config; docs/training.md):
# both layers fly the FIS's own command wherever it is predicted to resolve.
fis_first: true
