"""Studies built on the analyses: verification suite (sweeps and windows to come)."""
