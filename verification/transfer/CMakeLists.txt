# label: transfer (see verification/README.md)
