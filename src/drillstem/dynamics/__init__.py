"""Time-domain dynamics: integrators, two-step stepping, banded solvers, the time run."""
