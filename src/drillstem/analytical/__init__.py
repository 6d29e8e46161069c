"""Exact (analytical) natural frequencies of rods and beams, for verification.

Depends only on numpy and scipy. SI units throughout; frequencies are returned in Hz.

- :func:`rod_frequencies`: multi-section axial/torsional rods with optional series springs.
- :func:`beam_frequencies`: multi-span, multi-section Euler-Bernoulli/Rayleigh/Timoshenko beams.
- ``simply_supported_*`` and :func:`rotating_shaft_rayleigh`: closed forms for a uniform
  pinned-pinned beam.
"""

from .beams import BeamSection, beam_frequencies
from .closed_forms import (
    rotating_shaft_rayleigh,
    simply_supported_euler_bernoulli,
    simply_supported_rayleigh,
    simply_supported_timoshenko,
)
from .rods import RodSection, rod_frequencies

__all__ = [
    "BeamSection",
    "RodSection",
    "beam_frequencies",
    "rod_frequencies",
    "rotating_shaft_rayleigh",
    "simply_supported_euler_bernoulli",
    "simply_supported_rayleigh",
    "simply_supported_timoshenko",
]
