"""Studies built on the analyses: verification suite, sweeps along the well, parameter grids."""
