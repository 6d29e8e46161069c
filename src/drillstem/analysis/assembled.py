"""The whole-string system on the six DOFs per node, for users' own solvers (the DOFs of
docs/theory/model.md, The string and its mesh)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from ..case.loader import load_case
from ..case.model import Case
from ..case.operating_point import OperatingPoint
from .build import full_system
from .modal import RPM_TO_RAD_S

DOF_NAMES = ("u", "v", "phi_v", "w", "phi_w", "theta")


@dataclass
class AssembledSystem:
    """Free-DOF sparse matrices of M ẍ + (C + G) ẋ + K x = f about the static state (SI).

    ``stiffness`` is elastic + geometric (+ flow); ``gyroscopic`` is G at ``rpm``;
    ``dof_node`` and ``dof_name`` say which node and which of ``u, v, phi_v, w, phi_w, theta``
    each free DOF is; ``free`` indexes the free DOFs in the full 6-per-node numbering.
    """

    mass: sp.csr_matrix
    stiffness: sp.csr_matrix
    gyroscopic: sp.csr_matrix
    damping: sp.csr_matrix
    free: np.ndarray
    dof_node: np.ndarray
    dof_name: np.ndarray
    depth_m: np.ndarray
    rpm: float

    def to_frame(self):
        """The DOF map: one row per free DOF (node, dof name, node depth in m)."""
        import pandas as pd

        return pd.DataFrame(
            {"node": self.dof_node, "dof": self.dof_name, "depth_m": self.depth_m[self.dof_node]}
        )

    def to_dict(self) -> dict:
        """Sizes and the DOF map (matrices stay sparse objects)."""
        return {
            "free_dofs": int(len(self.free)),
            "nodes": int(len(self.depth_m)),
            "rpm": self.rpm,
            "dofs": [
                {"node": int(n), "dof": str(d)}
                for n, d in zip(self.dof_node, self.dof_name, strict=True)
            ],
        }


def _place(block: sp.spmatrix, index: np.ndarray, size: int) -> sp.csr_matrix:
    coo = sp.coo_matrix(block)
    return sp.coo_matrix((coo.data, (index[coo.row], index[coo.col])), shape=(size, size)).tocsr()


def assemble(
    case: Case | dict | str, rpm: float | None = None, wob: float | None = None
) -> AssembledSystem:
    """Assemble the full string (all DOFs) with its boundary conditions removed, at ``rpm``
    (rev/min) and ``wob`` (N); None: the case's own operating point.

    Examples:
        The simplified drill stem (C1): 160 + 100 elements, so 261 nodes × 6 DOFs = 1566, less
        6 at the fixed top, 5 at the bit (all but the twist) and 2 at the stabilizer (v, w):

        >>> from drillstem import assemble, load_case
        >>> from drillstem.examples import example_path
        >>> system = assemble(load_case(example_path("C1")))
        >>> system.mass.shape, system.stiffness.shape
        ((1553, 1553), (1553, 1553))
        >>> int((system.dof_name == "theta").sum()), int((system.dof_name == "v").sum())
        (260, 258)
    """
    case = load_case(case)
    point = OperatingPoint.of(case, wob=wob, rpm=rpm)
    rpm = point.rpm
    system = full_system(case, point=point)
    force = system.axial_force()
    n = system.mesh.n_nodes
    size = 6 * n
    nodes = np.arange(n)
    ka, ma, ca = system.axial_block()
    kt, mt, ct = system.torsion_block(force)
    kl, ml, cl = system.lateral_block(force, 0.0)
    gl = system.fe.lateral_gyroscopic() * (rpm * RPM_TO_RAD_S)
    iu, it = 6 * nodes, 6 * nodes + 5
    il = (6 * nodes[:, None] + np.arange(1, 5)[None, :]).ravel()
    mass = _place(ma, iu, size) + _place(mt, it, size) + _place(ml, il, size)
    stiff = _place(ka, iu, size) + _place(kt, it, size) + _place(kl, il, size)
    damp = _place(ca, iu, size) + _place(ct, it, size) + _place(cl, il, size)
    gyro = _place(gl, il, size)
    fixed = np.concatenate(
        [
            iu[system.axial_constraints().fixed],
            it[system.torsion_constraints().fixed],
            il[system.lateral_constraints(planes=2).fixed],
        ]
    )
    mask = np.ones(size, bool)
    mask[fixed] = False
    free = np.flatnonzero(mask)

    def reduce(a):
        return a[free][:, free].tocsr()

    return AssembledSystem(
        mass=reduce(mass),
        stiffness=reduce(stiff),
        gyroscopic=reduce(gyro),
        damping=reduce(damp),
        free=free,
        dof_node=free // 6,
        dof_name=np.array(DOF_NAMES)[free % 6],
        depth_m=system.mesh.x,
        rpm=float(rpm),
    )
