"""Field data: drilling and vibration logs read into SI, formation tops, the field analysis of
a log (stick-slip, severity classes, per-formation statistics) and drilling performance (rock
strength, MSE, ROP models and their calibration)."""
