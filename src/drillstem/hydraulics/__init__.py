"""Drilling hydraulics and the fluid coefficients of the fluid–structure models."""

from .fluid_loads import FluidLoads, fluid_loads, hole_diameter

__all__ = ["FluidLoads", "fluid_loads", "hole_diameter"]
