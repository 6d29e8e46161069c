"""Sparse assembly of the axial, torsional and lateral blocks, vectorised over elements.

Blocks (docs/theory/model.md, Modes): axial uses the nodal ``u`` DOFs, torsion the nodal ``θ``
DOFs, a lateral plane the pairs ``(w, φ)`` per node (index ``2 i + {0, 1}``), both lateral planes
together the quadruples ``(v, φv, w, φw)`` per node (index ``4 i + {0, 1, 2, 3}``). The full 6-DOF
ordering of docs/theory/model.md, The string and its mesh is ``(u, v, φv, w, φw, θ)`` per node.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np
import scipy.sparse as sp

from .elements import BendingMatrices, bar_matrices, bending_matrices, series_stiffness
from .mesh import Mesh

FULL_DOF = {"u": 0, "v": 1, "phi_v": 2, "w": 3, "phi_w": 4, "theta": 5}


def _assemble(element: np.ndarray, dofs: np.ndarray, size: int) -> sp.csr_matrix:
    """Sum element matrices ``(ne, k, k)`` with global DOFs ``(ne, k)`` into a CSR matrix."""
    k = element.shape[1]
    rows = np.repeat(dofs, k, axis=1).ravel()
    cols = np.tile(dofs, (1, k)).ravel()
    return sp.coo_matrix((element.ravel(), (rows, cols)), shape=(size, size)).tocsr()


@dataclass
class FEModel:
    """Element matrices of a meshed string, ready to assemble into sparse blocks.

    ``theory`` is ``euler-bernoulli`` or ``timoshenko``; ``rotary_inertia`` keeps ρI (and the
    gyroscopic matrix) in the Euler–Bernoulli element.
    """

    mesh: Mesh
    theory: str = "euler-bernoulli"
    rotary_inertia: bool = True

    @cached_property
    def bending(self) -> BendingMatrices:
        m = self.mesh
        EI = m.bending_rigidity
        rhoA = m.rho * m.area
        keep = 1.0 if (self.rotary_inertia or self.theory == "timoshenko") else 0.0
        rhoI = keep * m.rotary_per_length
        rhoJ = keep * m.polar_per_length
        kGA = m.shear_rigidity if self.theory == "timoshenko" else None
        return bending_matrices(m.length, EI, rhoA, rhoI, rhoJ, kGA)

    # -- DOF patterns ---------------------------------------------------------------------------
    @cached_property
    def _bar_dofs(self) -> np.ndarray:
        e = np.arange(self.mesh.n_elements)
        return np.stack([e, e + 1], axis=1)

    @cached_property
    def _plane_dofs(self) -> np.ndarray:
        e = 2 * np.arange(self.mesh.n_elements)
        return np.stack([e, e + 1, e + 2, e + 3], axis=1)

    @property
    def n_nodes(self) -> int:
        return self.mesh.n_nodes

    # -- axial and torsion ----------------------------------------------------------------------
    def axial(self) -> tuple[sp.csr_matrix, sp.csr_matrix, sp.csr_matrix]:
        """Axial stiffness (N/m), mass (kg) and tool dashpot damping (N·s/m), nodal u DOFs."""
        m = self.mesh
        k = series_stiffness(m.axial_rigidity / m.length, m.series_axial)
        K, M = bar_matrices(k, m.rho * m.area * m.length)
        C, _ = bar_matrices(m.dashpot_axial, np.zeros(m.n_elements))
        n = self.n_nodes
        Mg = _assemble(M, self._bar_dofs, n) + sp.diags(m.point_mass)
        return _assemble(K, self._bar_dofs, n), Mg.tocsr(), _assemble(C, self._bar_dofs, n)

    def torsion(self, n_top=None, n_bottom=None):
        """Torsional stiffness (N·m/rad, with the Wagner term of N), inertia, TVS damping."""
        m = self.mesh
        k = series_stiffness(m.torsional_rigidity / m.length, m.series_torsion)
        if n_top is not None:
            k = k + (m.polar / m.area) * 0.5 * (n_top + n_bottom) / m.length
        K, M = bar_matrices(k, m.polar_per_length * m.length)
        C, _ = bar_matrices(m.dashpot_torsion, np.zeros(m.n_elements))
        n = self.n_nodes
        Mg = _assemble(M, self._bar_dofs, n) + sp.diags(m.point_polar)
        return _assemble(K, self._bar_dofs, n), Mg.tocsr(), _assemble(C, self._bar_dofs, n)

    # -- one lateral plane ----------------------------------------------------------------------
    def plane(self, element: np.ndarray) -> sp.csr_matrix:
        """Assemble per-element 4×4 plane matrices on the ``(w, φ)`` DOFs of every node."""
        return _assemble(element, self._plane_dofs, 2 * self.n_nodes)

    def plane_stiffness(self) -> sp.csr_matrix:
        return self.plane(self.bending.stiffness)

    def plane_mass(self, added_mass_per_length: np.ndarray | None = None) -> sp.csr_matrix:
        """Bending mass (kg) plus an optional lateral added mass per element (kg/m)."""
        b = self.bending
        M = b.mass
        if added_mass_per_length is not None:
            M = M + b.translational_mass * added_mass_per_length[:, None, None]
        out = self.plane(M)
        pm = np.zeros(2 * self.n_nodes)
        pm[0::2] = self.mesh.point_mass
        if self.mesh.point_transverse is not None:
            pm[1::2] = self.mesh.point_transverse
        return (out + sp.diags(pm)).tocsr()

    def plane_geometric(self, n_top: np.ndarray, n_bottom: np.ndarray) -> sp.csr_matrix:
        """K_G (N/m) of an axial force linear over each element, ``n_top`` → ``n_bottom`` (N)."""
        b = self.bending
        return self.plane(
            b.geometric_top * n_top[:, None, None] + b.geometric_bottom * n_bottom[:, None, None]
        )

    def plane_translational(self, per_length: np.ndarray) -> sp.csr_matrix:
        """∫ c NwᵀNw ds for a per-element coefficient ``c`` (e.g. a viscous damping, N·s/m²)."""
        return self.plane(self.bending.translational_mass * per_length[:, None, None])

    def plane_coriolis(self, per_length: np.ndarray) -> sp.csr_matrix:
        """∫ c NwᵀNw' ds (non-symmetric) for a per-element coefficient ``c``."""
        return self.plane(self.bending.coriolis * per_length[:, None, None])

    @cached_property
    def plane_load_pattern(self) -> np.ndarray:
        """∫ Nw ds per element, shape (ne, 4): the consistent load of a unit distributed force."""
        from .elements import WEIGHTS, shape_functions, shear_parameter

        m = self.mesh
        phi = (
            shear_parameter(m.bending_rigidity, m.shear_rigidity, m.length)
            if self.theory == "timoshenko"
            else np.zeros(m.n_elements)
        )
        sf = shape_functions(m.length, phi)
        return np.einsum("g,egi->ei", WEIGHTS, sf.Nw) * m.length[:, None]

    def plane_gyroscopic_pattern(self) -> sp.csr_matrix:
        """∫ ρJ NφᵀNφ ds on one plane (kg·m²): the gyroscopic matrix per unit spin."""
        return self.plane(self.bending.polar_mass)

    # -- both lateral planes --------------------------------------------------------------------
    @cached_property
    def _plane_to_lateral(self) -> tuple[sp.csr_matrix, sp.csr_matrix]:
        """Selection matrices P_v, P_w: one-plane DOFs → two-plane DOFs (4 per node)."""
        n = self.n_nodes
        j = np.arange(2 * n)
        node, local = np.divmod(j, 2)
        pv = sp.csr_matrix((np.ones(2 * n), (4 * node + local, j)), shape=(4 * n, 2 * n))
        pw = sp.csr_matrix((np.ones(2 * n), (4 * node + 2 + local, j)), shape=(4 * n, 2 * n))
        return pv, pw

    def lateral(self, plane_matrix: sp.spmatrix) -> sp.csr_matrix:
        """The same plane matrix on both planes, uncoupled (4 DOFs per node)."""
        pv, pw = self._plane_to_lateral
        return (pv @ plane_matrix @ pv.T + pw @ plane_matrix @ pw.T).tocsr()

    @cached_property
    def _torque_pattern(self) -> np.ndarray:
        """∫ Nw'ᵀ Nφ' ds per element (ne, 4, 4): the pattern of the torque's lateral stiffness."""
        from .elements import _integrate, shape_functions, shear_parameter

        m = self.mesh
        phi = (
            shear_parameter(m.bending_rigidity, m.shear_rigidity, m.length)
            if self.theory == "timoshenko"
            else np.zeros(m.n_elements)
        )
        sf = shape_functions(m.length, phi)
        return _integrate(m.length, sf.dNw, sf.dNphi)

    def lateral_torque(self, torque: np.ndarray) -> sp.csr_matrix:
        """Greenhill's lateral stiffness of a torque M_t per element (N·m), both planes (N/m).

        From E I v'''' + M_t w''' − (N v')' = 0 and E I w'''' − M_t v''' − (N w')' = 0 the weak
        form couples δv' to M_t w'' and δw' to −M_t v''; its symmetric part is kept (Greenhill's
        semi-tangential torque: (M_t / 2EI)² + P/EI = (π/L)² for a pinned span).
        """
        pv, pw = self._plane_to_lateral
        a = self.plane(self._torque_pattern * torque[:, None, None])
        coupling = pw @ a @ pv.T - pv @ a @ pw.T
        return (0.5 * (coupling + coupling.T)).tocsr()

    def lateral_gyroscopic(self) -> sp.csr_matrix:
        """Gyroscopic matrix per unit spin (kg·m²): G_vw = ∫ρJ NφᵀNφ, G_wv = −G_vwᵀ."""
        pv, pw = self._plane_to_lateral
        g = self.plane_gyroscopic_pattern()
        return (pv @ g @ pw.T - pw @ g.T @ pv.T).tocsr()
