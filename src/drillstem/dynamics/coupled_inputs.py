"""The named inputs of the coupled run's compiled step loop (:func:`.coupled_kernel.run_steps`).

Each is a ``NamedTuple``: numba compiles it in nopython mode as a tuple (no cost over a plain one)
and the kernel reads its fields by name. Arrays are per contact node (``WallArrays``,
``ContactGuard``, ``ContactStats``) or per element (``ElementTerms``); SI throughout.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

__all__ = ["ContactGuard", "ContactStats", "ElementTerms", "RockState", "WallArrays", "no_wall"]


class WallArrays(NamedTuple):
    """The wall as the kernel sees it (:class:`.coupled_wall.Wall` as arrays)."""

    nodes: np.ndarray  # mesh node of each contact node (int64)
    clearance: np.ndarray  # m
    stiffness: np.ndarray  # N/m (N/m^1.5 for the Hertz law)
    damping: np.ndarray  # c_d: N·s/m (linear), N·s/m^1.25 (Hertz)
    mass: np.ndarray  # lumped translational mass, kg (the axial friction's stick limit)
    friction: np.ndarray  # μ
    radius: np.ndarray  # contact radius, m
    static_y: np.ndarray  # static position from the hole axis, m
    static_z: np.ndarray  # m
    force_y: np.ndarray  # the wall's static force on the node, N
    force_z: np.ndarray  # N
    law: int  # LINEAR or HERTZ (:mod:`.contact_law`)
    regularisation: float  # v_ε of the regularised Coulomb friction, m/s
    on: bool  # wall contact computed at all
    pin_nodes: np.ndarray  # full-gauge stabilizers' nodes (int64)
    pin_force: np.ndarray  # their static reaction, N
    pin_friction: np.ndarray  # their μ
    pin_radius: np.ndarray  # their contact radius, m
    history: np.ndarray  # δ⁺ at steps n − 1 and n − 2 per contact node (m, 2), m


def no_wall(pins=None) -> WallArrays:
    """No contact node: contact off, or on with the full-gauge stabilizers of ``pins`` only (a
    :class:`.coupled_wall.Wall` or ``WallArrays``: their friction torque)."""
    e0 = np.zeros(0)
    i0 = np.zeros(0, np.int64)
    h0 = np.zeros((0, 2))
    if pins is None:
        return WallArrays(i0, e0, e0, e0, e0, e0, e0, e0, e0, e0, e0, 0, 1.0, False, i0, e0, e0,
                          e0, h0)  # fmt: skip
    return WallArrays(
        i0, e0, e0, e0, e0, e0, e0, e0, e0, e0, e0, 0, 1.0, True, pins.pin_nodes, pins.pin_force,
        pins.pin_friction, pins.pin_radius, h0,
    )  # fmt: skip


class ContactGuard(NamedTuple):
    """The inverse masses of the friction's stick limit (1/kg, 1/(kg·m²))."""

    minv_lateral: np.ndarray  # (M⁻¹)_yy per contact node
    minv_torsion: np.ndarray  # (M⁻¹)_θθ per contact node
    minv_pin: np.ndarray  # (M⁻¹)_θθ per full-gauge stabilizer


class ContactStats(NamedTuple):
    """The run's contact and bit statistics, filled by the kernel."""

    in_contact: np.ndarray  # 1 while the node touches (int64)
    contact_steps: np.ndarray  # fine steps in contact in the summary window (int64)
    contact_max: np.ndarray  # largest normal force, N
    impacts: np.ndarray  # contacts begun in the summary window (int64)
    max_penetration: np.ndarray  # m
    bit: np.ndarray  # [W min, W max, steps W ≤ 0, steps, d sum] (N, N, -, -, m)
    friction: np.ndarray  # [contact evaluations with friction, those at the stick limit]


class ElementTerms(NamedTuple):
    """The axial–lateral and gyroscopic terms per element (:func:`.coupled_forces
    .axial_lateral_terms`)."""

    axial_stiffness: np.ndarray  # k_ax per element, N/m
    geometric: np.ndarray  # K_G,e(1 N) (ne, 4, 4), 1/m
    polar_mass: np.ndarray  # G₁,e (ne, 4, 4), kg·m
    parametric: bool  # the dynamic axial force's geometric stiffness on
    gyro: bool  # the gyroscopic term at each element's speed on
    omega_f: float  # the factorised speed, rad/s


class RockState(NamedTuple):
    """The rock under an RGD bit (:mod:`.bit_rock`)."""

    profile: np.ndarray  # the bottom-hole profile
    state: np.ndarray  # [profile index, its angle]
    bit: np.ndarray  # [d, W_f, W, T, bit axial position] (m, N, N, N·m, m)
