# label: hydrostatic (see verification/README.md)
