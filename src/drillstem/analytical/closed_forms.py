"""Closed-form natural frequencies of a uniform simply supported (pinned-pinned) beam.

Mode n = 1..count has the shape sin(k x) with k = n pi / L (1/m). All results are in Hz.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = [
    "simply_supported_euler_bernoulli",
    "simply_supported_rayleigh",
    "simply_supported_timoshenko",
    "rotating_shaft_rayleigh",
]

_TWO_PI = 2.0 * math.pi


def _check_positive(**values: float) -> None:
    for name, value in values.items():
        if not (math.isfinite(value) and value > 0.0):
            raise ValueError(f"{name} must be finite and > 0, got {value!r}")


def _check_non_negative(**values: float) -> None:
    for name, value in values.items():
        if not (math.isfinite(value) and value >= 0.0):
            raise ValueError(f"{name} must be finite and >= 0, got {value!r}")


def _wavenumbers(length: float, count: int) -> np.ndarray:
    count = int(count)
    if count < 0:
        raise ValueError("count must be >= 0")
    return np.arange(1, count + 1) * math.pi / length


def simply_supported_euler_bernoulli(
    length: float, bending_stiffness: float, mass_per_length: float, count: int = 5
) -> np.ndarray:
    """Euler-Bernoulli frequencies (Hz): omega = (n pi / L)**2 sqrt(EI / rhoA).

    Args: length L in m, bending_stiffness EI in N·m², mass_per_length rhoA in kg/m.
    """
    _check_positive(
        length=length, bending_stiffness=bending_stiffness, mass_per_length=mass_per_length
    )
    k = _wavenumbers(length, count)
    return k**2 * math.sqrt(bending_stiffness / mass_per_length) / _TWO_PI


def simply_supported_rayleigh(
    length: float,
    bending_stiffness: float,
    mass_per_length: float,
    rotary_inertia: float,
    count: int = 5,
) -> np.ndarray:
    """Rayleigh-beam frequencies (Hz): omega**2 = EI k**4 / (rhoA + rhoI k**2).

    Args: as :func:`simply_supported_euler_bernoulli` plus rotary_inertia rhoI in kg·m.
    """
    _check_positive(
        length=length, bending_stiffness=bending_stiffness, mass_per_length=mass_per_length
    )
    _check_non_negative(rotary_inertia=rotary_inertia)
    k = _wavenumbers(length, count)
    omega2 = bending_stiffness * k**4 / (mass_per_length + rotary_inertia * k**2)
    return np.sqrt(omega2) / _TWO_PI


def simply_supported_timoshenko(
    length: float,
    bending_stiffness: float,
    mass_per_length: float,
    rotary_inertia: float,
    shear_stiffness: float,
    count: int = 5,
) -> np.ndarray:
    """Timoshenko-beam frequencies (Hz) of the lower (flexural) branch.

    With w = W sin kx, phi = Phi cos kx the frequency equation is
    ``det [[rhoA w2 - kGA k2, kGA k], [kGA k, rhoI w2 - EI k2 - kGA]] = 0``, a quadratic in
    ``w2 = omega**2``; the smaller root is returned. Args: as :func:`simply_supported_rayleigh`
    plus shear_stiffness kGA in N.
    """
    _check_positive(
        length=length,
        bending_stiffness=bending_stiffness,
        mass_per_length=mass_per_length,
        shear_stiffness=shear_stiffness,
    )
    _check_non_negative(rotary_inertia=rotary_inertia)
    k = _wavenumbers(length, count)
    k2 = k**2
    EI, rA, rI, kGA = bending_stiffness, mass_per_length, rotary_inertia, shear_stiffness
    # rA rI x**2 - bb x + cc = 0
    bb = rA * (EI * k2 + kGA) + rI * kGA * k2
    cc = kGA * EI * k2**2
    disc = np.sqrt(np.maximum(bb * bb - 4.0 * rA * rI * cc, 0.0))
    omega2 = 2.0 * cc / (bb + disc)  # smaller root, stable also for rI = 0
    return np.sqrt(omega2) / _TWO_PI


def rotating_shaft_rayleigh(
    length: float,
    bending_stiffness: float,
    mass_per_length: float,
    rotary_inertia: float,
    polar_inertia: float,
    spin_speed: float,
    count: int = 5,
) -> tuple[np.ndarray, np.ndarray]:
    """Forward and backward whirl frequencies (Hz) of a spinning simply supported Rayleigh shaft.

    With m = rhoA + rhoI k**2, g = rhoJ k**2 Omega and kk = EI k**4, the forward whirl solves
    ``m w**2 - g w - kk = 0`` and the backward whirl ``m w**2 + g w - kk = 0`` (positive roots).
    Forward rises and backward falls with spin.

    Args: as :func:`simply_supported_rayleigh` plus polar_inertia rhoJ in kg·m and spin_speed
    Omega in rad/s (>= 0).

    Returns:
        ``(forward, backward)`` arrays in Hz.
    """
    _check_positive(
        length=length, bending_stiffness=bending_stiffness, mass_per_length=mass_per_length
    )
    _check_non_negative(
        rotary_inertia=rotary_inertia, polar_inertia=polar_inertia, spin_speed=spin_speed
    )
    k = _wavenumbers(length, count)
    k2 = k**2
    m = mass_per_length + rotary_inertia * k2
    g = polar_inertia * k2 * spin_speed
    kk = bending_stiffness * k2**2
    root = np.sqrt(g * g + 4.0 * m * kk)
    forward = (g + root) / (2.0 * m)
    backward = 2.0 * kk / (g + root)  # = (root - g) / (2 m) without cancellation
    return forward / _TWO_PI, backward / _TWO_PI
