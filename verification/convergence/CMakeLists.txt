# label: convergence (see verification/README.md)
