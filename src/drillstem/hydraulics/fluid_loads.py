"""Per-element fluid coefficients of the fluid–structure models (MODEL.md §7).

Everything here is per element of a mesh, SI: added mass (kg/m), flow softening (N, on the K_G
pattern), Coriolis coefficient (kg/s), normal viscous damping (N·s/m²), and the axial loads that
enter the static state (annular shear on the string, N/m; annular frictional gradient, Pa/m).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..case.errors import CaseError
from ..case.model import Case
from ..fem.mesh import Mesh

IMPLEMENTED_MODELS = ("none", "added-mass", "reference")


def hole_diameter(case: Case, depth: np.ndarray) -> np.ndarray:
    """Hole or casing inner diameter at each depth, m (NaN where neither is given)."""
    open_hole = case.wellbore.diameter or case.bit.diameter
    out = np.full(np.shape(depth), np.nan if open_hole is None else open_hole, dtype=float)
    for casing in case.wellbore.casing:
        # a casing runs from surface to its shoe; where several cover a depth, the smallest ID rules
        out = np.where(depth < casing.shoe_depth, np.fmin(out, casing.id), out)
    return out


@dataclass(frozen=True)
class FluidLoads:
    """Fluid coefficients per element of one mesh (all zero for a dry string)."""

    density: float  # kg/m³ acting on the string (0: dry)
    added_mass: np.ndarray  # kg/m, lateral
    softening: np.ndarray  # N: ρ_f A_i U_i² + χ ρ_f A_o U_o² (enters as −softening on K_G)
    coriolis: np.ndarray  # kg/s: 2(ρ_f A_i U_i − χ ρ_f A_o U_o)
    viscous: np.ndarray  # N·s/m²: c_v
    annular_shear: np.ndarray  # N/m: F_ann, upward on the string
    annular_gradient: np.ndarray  # Pa/m: G_f
    confinement: np.ndarray  # χ

    @property
    def has_flow_terms(self) -> bool:
        return bool(np.any(self.softening) or np.any(self.coriolis) or np.any(self.viscous))


def fluid_loads(case: Case, mesh: Mesh) -> FluidLoads:
    """The fluid coefficients of ``case.fluid`` on each element of ``mesh``."""
    fluid = case.fluid
    model = fluid.resolved_model
    ne = mesh.n_elements
    zeros = np.zeros(ne)
    if model == "none":
        return FluidLoads(0.0, zeros, zeros, zeros, zeros, zeros, zeros, np.ones(ne))
    if model not in IMPLEMENTED_MODELS:
        raise CaseError(
            f"fluid.model: {model!r} is not available in this version (expected one of "
            f"{', '.join(IMPLEMENTED_MODELS)})"
        )
    if fluid.bit_pressure_load != "effective-tension":
        raise CaseError("fluid.bit_pressure_load: 'dissertation' is not available in this version")
    rho = fluid.density
    od, idd = mesh.od, mesh.id
    a_o = np.pi / 4 * od**2
    a_i = np.pi / 4 * idd**2
    dh = hole_diameter(case, mesh.element_midpoints)
    if np.any(np.isnan(dh)):
        chi = np.ones(ne)
        confined = False
    else:
        if np.any(dh <= od):
            e = int(np.flatnonzero(dh <= od)[0])
            raise CaseError(
                f"wellbore: hole diameter {dh[e]:g} m at {mesh.element_midpoints[e]:.1f} m is not "
                f"larger than the string OD {od[e]:g} m"
            )
        chi = (dh**2 + od**2) / (dh**2 - od**2)
        confined = True
    added = rho * a_i + chi * rho * a_o
    if model == "added-mass":
        return FluidLoads(rho, added, zeros, zeros, zeros, zeros, zeros, chi)
    # reference model (Paidoussis et al. 2008, Ritto et al. 2009)
    if fluid.annular_velocity is not None:
        u_o = np.full(ne, fluid.annular_velocity)
        u_i = np.full(ne, fluid.pipe_velocity or 0.0)
        if not confined:
            dh = od  # no hole given: no annular friction gradient beyond the pipe's own share
    else:
        q = fluid.flow_rate or 0.0
        if q > 0 and not confined:
            raise CaseError(
                "wellbore.diameter: a flow rate needs the hole diameter (or bit.diameter)"
            )
        a_ann = np.pi / 4 * (dh**2 - od**2) if confined else np.ones(ne)
        u_o = q / a_ann
        u_i = np.where(a_i > 0, q / np.where(a_i > 0, a_i, 1.0), 0.0)
    cf = fluid.friction_coefficient
    softening = rho * a_i * u_i**2 + chi * rho * a_o * u_o**2
    coriolis = 2 * (rho * a_i * u_i - chi * rho * a_o * u_o)
    viscous = 0.5 * cf * rho * od * u_o
    f_ann = 0.5 * cf * rho * od * u_o**2
    a_ann = np.pi / 4 * (dh**2 - od**2)
    with np.errstate(divide="ignore", invalid="ignore"):
        g_f = np.where(a_ann > 0, f_ann * (1 + dh / od) / np.where(a_ann > 0, a_ann, 1.0), 0.0)
    return FluidLoads(rho, added, softening, coriolis, viscous, f_ann, g_f, chi)
