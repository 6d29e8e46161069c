"""Exact oilfield unit factors to SI (international inch and foot, avoirdupois pound,
standard gravity, US gallon), as used by the published drilling-performance constants."""

INCH = 0.0254  # m
FOOT = 0.3048  # m
LBF = 0.45359237 * 9.80665  # N (4.4482216152605)
KLBF = 1000.0 * LBF  # N
PSI = LBF / INCH**2  # Pa (6894.757…)
FT_PER_H = FOOT / 3600.0  # m/s
FT_LBF = FOOT * LBF  # N·m
LBM_PER_GAL = 0.45359237 / 3.785411784e-3  # kg/m³ (119.826…)
KLBF_PER_IN = KLBF / INCH  # N/m (175 126.8…)
MPA = 1e6  # Pa
