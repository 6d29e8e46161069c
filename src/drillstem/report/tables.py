"""Rich tables of cases and results for the terminal."""

from __future__ import annotations

from rich.table import Table

from ..case.model import Case
from ..case.units import GRAVITY
from ..fem.sections import case_sections


def string_rows(case: Case) -> list[dict]:
    """Per component: depths (m), OD/ID (m), weight in air and buoyed (N)."""
    rows = []
    top = 0.0
    rho_f = case.fluid.effective_density
    for component, section in zip(case.string, case_sections(case), strict=True):
        air = section.mass_per_length * GRAVITY * component.length
        if component.unbalance_mass:
            air += component.unbalance_mass * GRAVITY
        buoyed = air * (1 - rho_f / section.density)
        rows.append(
            {
                "kind": component.kind,
                "length_m": component.length,
                "od_m": component.od,
                "id_m": component.id,
                "top_m": top,
                "bottom_m": top + component.length,
                "weight_air_n": air,
                "weight_buoyed_n": buoyed,
            }
        )
        top += component.length
    return rows


def string_table(case: Case) -> Table:
    table = Table(title=f"{case.name}: string, top to bit")
    for col in (
        "#",
        "component",
        "length m",
        "OD in",
        "ID in",
        "top m",
        "bottom m",
        "air kN",
        "buoyed kN",
    ):
        table.add_column(col, justify="right" if col not in ("component",) else "left")
    rows = string_rows(case)
    for i, r in enumerate(rows):
        table.add_row(
            str(i),
            r["kind"],
            f"{r['length_m']:.2f}",
            f"{r['od_m'] / 0.0254:.3f}",
            f"{r['id_m'] / 0.0254:.3f}",
            f"{r['top_m']:.2f}",
            f"{r['bottom_m']:.2f}",
            f"{r['weight_air_n'] / 1e3:.1f}",
            f"{r['weight_buoyed_n'] / 1e3:.1f}",
        )
    table.add_section()
    table.add_row(
        "",
        "total",
        f"{case.total_length:.2f}",
        "",
        "",
        "",
        "",
        f"{sum(r['weight_air_n'] for r in rows) / 1e3:.1f}",
        f"{sum(r['weight_buoyed_n'] for r in rows) / 1e3:.1f}",
    )
    return table


def stabilizer_table(case: Case) -> Table:
    table = Table(title="stabilizers")
    table.add_column("#", justify="right")
    table.add_column("depth from top m", justify="right")
    table.add_column("distance from bit m", justify="right")
    total = case.total_length
    for i, depth in enumerate(case.stabilizer_depths()):
        table.add_row(str(i), f"{depth:.2f}", f"{total - depth:.2f}")
    return table


def statics_table(result) -> Table:
    table = Table(title=f"{result.case_name}: static state at WOB {result.wob_n / 1e3:.1f} kN")
    table.add_column("quantity")
    table.add_column("value", justify="right")
    npd = result.neutral_point_depth_m
    span = result.buckled_span
    rows = [
        ("hook load", f"{result.hook_load_n / 1e3:.1f} kN"),
        ("true tension, top joint", f"{result.true_tension_top_n / 1e3:.1f} kN"),
        ("axial force at top", f"{result.axial_force_top_n / 1e3:.1f} kN"),
        ("axial force at bit", f"{result.axial_force_bit_n / 1e3:.1f} kN"),
        ("neutral point", "none" if npd is None else f"{npd:.1f} m"),
        ("buckled", "YES" if result.buckled else "no"),
        ("buckled span", "—" if span is None else f"{span[0]:.1f}–{span[1]:.1f} m"),
        (
            "buckling WOB",
            "none up to the buoyed weight"
            if result.buckling_wob_n is None
            else f"{result.buckling_wob_n / 1e3:.1f} kN",
        ),
    ]
    contact = getattr(result, "contact", None)
    if contact is not None:  # the string lying on the wall (issue 11)
        tangency = contact.tangency_md_m
        rows += [
            ("support", "contact with the wall"),
            ("bit side force", f"{contact.bit_side_force_n / 1e3:+.2f} kN ({contact.tendency})"),
            ("bit tilt", f"{contact.bit_tilt_deg:+.3f}°"),
            ("tangency", "—" if tangency is None else f"{tangency:.1f} m"),
            ("max penetration", f"{1e3 * contact.max_penetration_m:.3f} mm"),
        ]
    for k, v in rows:
        table.add_row(k, v)
    return table


def modes_table(result) -> Table:
    table = Table(title=f"{result.case_name}: modes ({result.theory}, {result.rpm:g} rpm)")
    for col in (
        "#",
        "type",
        "scope",
        "f Hz",
        "critical rpm",
        "ζ",
        "mult",
        "whirl",
        "stable",
        "BHA share",
        "peak depth m",
        "boundary",
    ):
        table.add_column(col, justify="left" if col in ("type", "scope", "whirl") else "right")
    for m in result.modes:
        table.add_row(
            str(m.index),
            m.type,
            m.scope,
            f"{m.frequency_hz:.4f}",
            ", ".join(f"{r:.1f}" for r in m.critical_rpm) or "—",
            f"{m.damping_ratio:.4f}",
            str(m.multiplicity),
            m.whirl or "—",
            "yes" if m.stable else "NO",
            f"{m.bha_energy_share:.2f}",
            f"{m.peak_depth_m:.1f}",
            "sensitive" if m.boundary_sensitive else "",
        )
    return table


def crossings_table(diagram) -> Table:
    table = Table(title=f"{diagram.case_name}: Campbell crossings (critical speeds)")
    for col in ("type", "whirl", "order", "rpm", "f Hz"):
        table.add_column(col, justify="right" if col in ("order", "rpm", "f Hz") else "left")
    for c in diagram.crossings:
        table.add_row(
            c["type"],
            c["whirl"] or "—",
            f"{c['order']:g}",
            f"{c['rpm']:.2f}",
            f"{c['frequency_hz']:.4f}",
        )
    return table


def verification_table(rows) -> Table:
    table = Table(title="drillstem verification: finite elements against exact solutions")
    for col in ("check", "mode", "FE", "reference", "error %", "tolerance %", "ok"):
        table.add_column(col, justify="left" if col == "check" else "right")
    for r in rows:
        table.add_row(
            r.check,
            str(r.mode),
            f"{r.computed:.6g}",
            f"{r.reference:.6g}",
            f"{r.error_percent:+.4f}",
            f"{r.tolerance_percent:g}",
            "[green]yes[/]" if r.ok else "[red]NO[/]",
        )
    return table


PSI = 6894.757293168  # Pa per psi
GPM = 3.785411784e-3 / 60  # m³/s per US gal/min
PPG = 119.8264273  # kg/m³ per lb/gal


def hydraulics_tables(result) -> list[Table]:
    """Rheology, sections (SI with psi alongside) and totals of a hydraulics result."""
    r = result.rheology
    rheo = Table(title=f"{result.case_name}: rheology ({r.model}, losses by the {result.law} law)")
    rheo.add_column("parameter")
    rheo.add_column("value", justify="right")
    for label, value, unit in (
        ("yield stress τ_y", r.yield_stress_pa, "Pa"),
        ("consistency K", r.consistency_pa_sn, "Pa·sⁿ"),
        ("flow index n", r.flow_index, ""),
        ("plastic viscosity PV", r.plastic_viscosity_pa_s, "Pa·s"),
        ("yield point YP", r.yield_point_pa, "Pa"),
    ):
        if value is not None:
            rheo.add_row(label, f"{value:.4g} {unit}".strip())
    if r.pipe is not None:
        rheo.add_row("power law, pipe n / K", f"{r.pipe.n:.4f} / {r.pipe.k_pa_sn:.4g} Pa·sⁿ")
        rheo.add_row(
            "power law, annulus n / K", f"{r.annulus.n:.4f} / {r.annulus.k_pa_sn:.4g} Pa·sⁿ"
        )
    sections = Table(
        title=f"sections at {result.flow_rate:.4g} m³/s "
        f"({result.flow_rate / GPM:.0f} gal/min), {result.density:.0f} kg/m³ "
        f"({result.density / PPG:.2f} lb/gal)"
    )
    for col in (
        "where",
        "top m",
        "bottom m",
        "V m/s",
        "Re",
        "Re crit",
        "regime",
        "f",
        "dP/dx Pa/m",
        "loss bar",
        "loss psi",
    ):
        sections.add_column(col, justify="left" if col in ("where", "regime") else "right")
    for s in result.string + result.annulus:
        f = s.flow
        sections.add_row(
            s.where,
            f"{s.top_m:.1f}",
            f"{s.bottom_m:.1f}",
            f"{f.velocity_m_s:.3f}",
            f"{f.reynolds:.0f}",
            f"{f.critical_reynolds:.0f}",
            f.regime,
            f"{f.friction_factor:.5f}",
            f"{f.gradient_pa_m:.1f}",
            f"{s.pressure_loss_pa / 1e5:.2f}",
            f"{s.pressure_loss_pa / PSI:.0f}",
        )
    totals = Table(title="totals")
    totals.add_column("quantity")
    totals.add_column("SI", justify="right")
    totals.add_column("field", justify="right")
    bit = result.bit
    rows = [
        ("string losses", result.string_loss_pa, "pressure"),
        ("annulus losses", result.annulus_loss_pa, "pressure"),
        ("bit pressure drop", bit.pressure_drop_pa, "pressure"),
        ("pump pressure", result.pump_pressure_pa, "pressure"),
    ]
    for label, value, _ in rows:
        totals.add_row(label, f"{value / 1e5:.2f} bar", f"{value / PSI:.0f} psi")
    totals.add_row(
        "total flow area",
        f"{bit.total_flow_area_m2 * 1e4:.3f} cm²",
        f"{bit.total_flow_area_m2 / 0.0254**2:.4f} in²",
    )
    totals.add_row(
        "nozzle velocity",
        f"{bit.nozzle_velocity_m_s:.1f} m/s",
        f"{bit.nozzle_velocity_m_s / 0.3048:.0f} ft/s",
    )
    totals.add_row(
        "hydraulic power",
        f"{bit.hydraulic_power_w / 1e3:.1f} kW",
        f"{bit.hydraulic_power_w / 745.699872:.0f} hp",
    )
    totals.add_row(
        "jet impact force",
        f"{bit.impact_force_n / 1e3:.2f} kN",
        f"{bit.impact_force_n / 4.4482216152605:.0f} lbf",
    )
    ecd = float(result.ecd(result.depth_m))
    totals.add_row("ECD at the bit", f"{ecd:.1f} kg/m³", f"{ecd / PPG:.2f} lb/gal")
    return [rheo, sections, totals]


def peaks_table(result) -> Table:
    table = Table(
        title=f"{result.case_name}: response peaks ({', '.join(result.sources) or 'none'})"
    )
    for col in ("probe depth m", "type", "rpm"):
        table.add_column(col, justify="right" if col != "type" else "left")
    for p in result.peaks():
        table.add_row(f"{p['depth_m']:.1f}", p["type"], f"{p['rpm']:.1f}")
    return table


def simulation_table(result) -> Table:
    summary = result.to_dict()
    table = Table(
        title=f"{result.case_name}: {summary['method']}, Δt {summary['dt_s']:.3g} s, "
        f"{summary['steps']} steps; summary from {result.summary_start_s:g} s"
    )
    for col in (
        "probe m",
        "lateral RMS g",
        "class",
        "lateral peak g",
        "class",
        "rpm min",
        "rpm max",
        "stick-slip",
        "class",
    ):
        table.add_column(col, justify="right")
    for p in summary["probes"]:
        table.add_row(
            f"{p['depth_m']:.1f}",
            f"{p['lateral_rms_g']:.3f}",
            p["lateral_rms_class"],
            f"{p['lateral_peak_g']:.3f}",
            p["lateral_peak_class"],
            f"{p['rpm_min']:.1f}",
            f"{p['rpm_max']:.1f}",
            f"{p['stick_slip']:.2f}",
            p["stick_slip_class"],
        )
    return table


def critical_speeds_table(table) -> Table:
    out = Table(title=f"{table.case_name}: critical speeds against bit depth")
    for col in (
        "depth m",
        "WOB kN",
        "rpm",
        "axial crit. rpm",
        "torsional crit. rpm",
        "lateral crit. rpm",
        "unsafe",
    ):
        out.add_column(col, justify="right")
    for r in table.rows:
        cells = []
        for kind in ("axial", "torsional", "lateral"):
            crit = sorted(
                {round(c, 1) for m in r["modes"] if m["type"] == kind for c in m["critical_rpm"]}
            )
            cells.append(", ".join(f"{c:g}" for c in crit[:4]) or "—")
        unsafe = ", ".join(f"{u['type']} {u['critical_rpm']:.0f}" for u in r["unsafe"])
        out.add_row(
            f"{r['depth_m']:.0f}",
            f"{r['wob_n'] / 1e3:.1f}",
            f"{r['rpm']:.0f}",
            *cells,
            unsafe or (r["error"] or ""),
        )
    return out
