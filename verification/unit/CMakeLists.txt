# label: unit (see verification/README.md)
