"""Section and material properties of each string component, SI."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..case.model import Case, Component, Material
from ..case.units import GRAVITY  # noqa: F401  (re-exported)


def cowper_shear_coefficient(poisson_ratio: float, inner_outer_ratio: float) -> float:
    """Cowper's shear coefficient of a hollow circular section (Cowper 1966; docs/theory/model.md,
    Element matrices)."""
    nu, m2 = poisson_ratio, inner_outer_ratio**2
    a = (1 + m2) ** 2
    return 6 * (1 + nu) * a / ((7 + 6 * nu) * a + (20 + 12 * nu) * m2)


@dataclass(frozen=True)
class Section:
    """Properties of one component: lengths in m, moduli in Pa, density in kg/m³."""

    od: float
    id: float
    youngs_modulus: float
    shear_modulus: float
    density: float
    shear_coefficient: float
    poisson_ratio: float

    @property
    def area(self) -> float:
        """Steel cross-section A, m²."""
        return np.pi / 4 * (self.od**2 - self.id**2)

    @property
    def outer_area(self) -> float:
        """A_o = π OD²/4, m²."""
        return np.pi / 4 * self.od**2

    @property
    def inner_area(self) -> float:
        """A_i = π ID²/4, m²."""
        return np.pi / 4 * self.id**2

    @property
    def second_moment(self) -> float:
        """I, m⁴."""
        return np.pi / 64 * (self.od**4 - self.id**4)

    @property
    def polar_moment(self) -> float:
        """J = Ip = 2I, m⁴."""
        return 2 * self.second_moment

    @property
    def mass_per_length(self) -> float:
        """ρA, kg/m."""
        return self.density * self.area


def component_section(component: Component, material: Material) -> Section:
    """Resolve a component's section with the case's default material where it gives none."""
    young = component.youngs_modulus or material.youngs_modulus
    nu = component.poisson_ratio if component.poisson_ratio is not None else material.poisson_ratio
    density = component.steel_density(material)
    ks = component.shear_coefficient or material.shear_coefficient
    if ks == "cowper":
        ks = cowper_shear_coefficient(nu, component.id / component.od)
    return Section(
        od=component.od,
        id=component.id,
        youngs_modulus=young,
        shear_modulus=young / (2 * (1 + nu)),
        density=density,
        shear_coefficient=float(ks),
        poisson_ratio=nu,
    )


def case_sections(case: Case) -> list[Section]:
    """Sections of every component of the case, top to bit."""
    return [component_section(c, case.material) for c in case.string]
