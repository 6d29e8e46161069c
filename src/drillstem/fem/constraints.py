"""Boundary conditions as removed DOFs, with the map from reduced to full DOFs."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp


@dataclass(frozen=True)
class Constraints:
    """Fixed DOFs of one block; ``free`` maps reduced DOFs to block DOFs."""

    size: int
    fixed: np.ndarray

    @property
    def free(self) -> np.ndarray:
        mask = np.ones(self.size, dtype=bool)
        mask[self.fixed] = False
        return np.flatnonzero(mask)

    def reduce(self, matrix: sp.spmatrix) -> sp.csr_matrix:
        """The free-free part of a block matrix."""
        f = self.free
        return sp.csr_matrix(matrix)[f][:, f].tocsr()

    def expand(self, vectors: np.ndarray) -> np.ndarray:
        """Reduced vectors (n_free, k) back onto the block's DOFs, zeros where fixed."""
        out = np.zeros((self.size,) + vectors.shape[1:], dtype=vectors.dtype)
        out[self.free] = vectors
        return out


def nodal_constraints(n_nodes: int, fixed_nodes: list[int]) -> Constraints:
    """Constraints of a block with one DOF per node (axial or torsion)."""
    return Constraints(n_nodes, np.unique(np.asarray(fixed_nodes, dtype=int)))


def plane_constraints(
    n_nodes: int, lateral_nodes: list[int], slope_nodes: list[int], planes: int = 1
) -> Constraints:
    """Constraints of one lateral plane (2 DOFs per node) or both (``planes=2``, 4 per node)."""
    per = 2 * planes
    fixed = []
    for offset in range(0, per, 2):
        fixed += [per * n + offset for n in lateral_nodes]
        fixed += [per * n + offset + 1 for n in slope_nodes]
    return Constraints(per * n_nodes, np.unique(np.asarray(fixed, dtype=int)))
