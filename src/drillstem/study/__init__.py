"""Studies built on the analyses: verification suite, sweeps along the well, parameter grids.

The parameter study is :func:`drillstem.parameter_study` (:mod:`.vary`).
"""
