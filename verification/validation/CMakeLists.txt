# label: validation (see verification/README.md)
