"""The rows of the result tables, built once: the terminal tables (rich) and the HTML report's
tables both take their columns and cells from here, as both take a time run's probe cells
from :func:`.time_run_tables.probe_cells` and a critical-speed row's from
:func:`.tables.critical_speed_cells`. Each function gives text cells in the units ``u`` (an
:class:`~drillstem.case.output_units.OutputUnits`); a face only lays them out.
"""

from __future__ import annotations

from ..case.output_units import OutputUnits


def _num(u: OutputUnits, value, quantity: str, digits: int = 1) -> str:
    return "—" if value is None else f"{u.to(value, quantity):.{digits}f}"


def statics_rows(result, u: OutputUnits) -> list[tuple[str, str]]:
    """(quantity, value) of a static state: hook load, tensions, neutral point, buckling and,
    on the wall, the contact state (bit side force, tilt, tangency, penetration, free spans)."""
    npd = result.neutral_point_depth_m
    span = result.buckled_span
    length = u.label("length")
    rows = [
        ("hook load", u.format(result.hook_load_n, "force")),
        ("true tension, top joint", u.format(result.true_tension_top_n, "force")),
        ("axial force at top", u.format(result.axial_force_top_n, "force")),
        ("axial force at bit", u.format(result.axial_force_bit_n, "force")),
        ("neutral point", "none" if npd is None else u.format(npd, "length")),
        ("buckled", "YES" if result.buckled else "no"),
        (
            "buckled span",
            "—"
            if span is None
            else f"{_num(u, span[0], 'length')}–{_num(u, span[1], 'length')} {length}",
        ),
        ("buckling WOB", result.buckling_wob_text(lambda v: u.format(v, "force"))),
    ]
    contact = getattr(result, "contact", None)
    if contact is not None:  # the string lying on the wall
        tangency = contact.tangency_md_m
        rows += [
            ("support", "contact with the wall"),
            ("bit side force", f"{contact.bit_side_force_n / 1e3:+.2f} kN ({contact.tendency})"),
            ("bit tilt", f"{contact.bit_tilt_deg:+.3f}°"),
            (
                "tangency (above the top stabilizer)",
                "—" if tangency is None else f"{_num(u, tangency, 'length')} {length}",
            ),
            ("max penetration", f"{1e3 * contact.max_penetration_m:.3f} mm"),
        ]
        for span in getattr(contact, "spans", []):  # free span of each stabilizer interval
            touches = "touches the wall" if span["touches_wall"] else "clear of the wall"
            rows.append(
                (
                    f"span {span['from']}–{span['to']}",
                    f"{_num(u, span['from_md_m'], 'length')}–{_num(u, span['to_md_m'], 'length')}"
                    f" {length}, free {_num(u, span['free_span_m'], 'length', 2)} {length}, "
                    f"{touches}",
                )
            )
    return rows


MODES_LEGEND = (
    "ζ: damping ratio; ×: how many modes share this frequency (2: a lateral pair); "
    "in BHA: share of the mode's energy in the BHA, %; at: depth of the largest amplitude; "
    "top-sensitive: the frequency moves when the BHA sub-model's pinned top is moved up "
    "(read with care)"
)

#: the columns of a mode that hold text (left-aligned); the others are numbers
MODE_TEXT_COLUMNS = ("type", "scope", "whirl", "family")


def mode_columns(u: OutputUnits) -> list[str]:
    """The headers of :func:`mode_cells`."""
    return [
        "#",
        "type",
        "scope",
        "f (Hz)",
        "critical (rpm)",
        "ζ",
        "×",
        "whirl",
        "stable",
        "in BHA (%)",
        "family",
        u.header("at", "length"),
        "top-sensitive",
    ]


def mode_cells(mode, u: OutputUnits) -> list[str]:
    """One mode's row: frequency (Hz), critical speeds (rpm), damping ratio, multiplicity,
    whirl, stability, the BHA's share of its energy (%), family, peak depth, whether the BHA
    sub-model's top moves it."""
    return [
        str(mode.index),
        mode.type,
        mode.scope,
        f"{mode.frequency_hz:.4f}",
        ", ".join(f"{r:.1f}" for r in mode.critical_rpm) or "—",
        f"{mode.damping_ratio:.4f}",
        str(mode.multiplicity),
        mode.whirl or "—",
        "yes" if mode.stable else "NO",
        f"{100 * mode.bha_energy_share:.0f}",
        (mode.family or "—").replace("_", " "),
        _num(u, mode.peak_depth_m, "length"),
        "yes" if mode.boundary_sensitive else "",
    ]


#: the headers of :func:`crossing_cells`
CROSSING_COLUMNS = ("type", "whirl", "order (×rpm)", "rpm", "f (Hz)")


def crossing_cells(crossing: dict) -> list[str]:
    """One crossing of a Campbell diagram: mode type, whirl, excitation order, rpm, Hz."""
    return [
        crossing["type"],
        crossing["whirl"] or "—",
        f"{crossing['order']:g}",
        f"{crossing['rpm']:.2f}",
        f"{crossing['frequency_hz']:.4f}",
    ]
