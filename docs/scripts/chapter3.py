"""Reproduce the chapter-3 comparison of docs/validation.md (C4 tools, C5 wells, buckled cases).

Run with ``OPENBLAS_NUM_THREADS=1 python docs/scripts/chapter3.py``; prints the tables in
Markdown. The bundled example files are used as they are; only extra output probes are added
(a probe selects an output node and does not change the run), and for the torsional
frequencies the damping is removed so that the frequencies are the undamped ones.
"""

from __future__ import annotations

import copy
import time

import numpy as np

import drillstem as ds
from drillstem.analysis.simulation import simulate
from drillstem.case import read_mapping
from drillstem.examples import example_path

C4_RUNS = {
    "no tool": "C4-no-tool",
    "TVS 7200 kN·m/rad": "C4",
    "TVS 5 kN·m/rad": "C4-compliant-TVS",
    "IVS 1500 kg": "C4-IVS",
}
# 540 mid drill pipe, 1130 mid collar above the stabilizer, 1180 stabilizer (the dissertation's
# "middle of the collar"), 1230 mid span between the stabilizer and the bit; the bit is added
C4_PROBES = [540.0, 1130.0, 1180.0, 1230.0]
C5_RUNS = {"A (TVS)": "C5-A", "B (IVS)": "C5-B", "C 20 kN (none)": "C5-C-20kN"}
NEAR_BIT = 5.0  # m above the bit, as the dissertation's Fig. 3.13


def case_dict(name: str) -> dict:
    return copy.deepcopy(read_mapping(example_path(name)))


def run(data: dict) -> tuple[object, float]:
    start = time.perf_counter()
    result = simulate(data)
    return result, time.perf_counter() - start


def probe_rows(result) -> list[dict]:
    mask = result.summary_mask
    rows = []
    for probe, summary in zip(result.probes, result.to_dict()["probes"], strict=True):
        acc = probe.torsional_acceleration[mask]
        summary = dict(summary)
        summary["lateral_peak_mm"] = 1e3 * float(np.max(probe.lateral_m[mask]))
        summary["torsional_acc_rms"] = float(np.sqrt(np.mean(acc**2)))
        summary["torsional_acc_peak"] = float(np.max(np.abs(acc)))
        rows.append(summary)
    return rows


def line(cells) -> str:
    return "| " + " | ".join(str(c) for c in cells) + " |"


def statics_table() -> None:
    print("\n### Buckling status (each file's own fluid and flow)\n")
    print(line(["case", "WOB, kN", "buckled", "buckling WOB, kN", "span, m"]))
    for name in ["C4-printed", "C4-no-tool", "C4", "C4-IVS", "C5-A", "C5-B", "C5-C",
                 "C5-C-20kN", "C8-printed", "C8"]:
        state = ds.statics(example_path(name))
        wob = -state.to_dict()["axial_force_bit_n"] / 1e3
        span = state.to_dict().get("buckled_span")
        span_text = f"{span['top_m']:g}–{span['bottom_m']:g}" if span else "—"
        print(line([name, f"{wob:g}", state.buckled, f"{state.buckling_wob_n / 1e3:.1f}",
                    span_text]))


def undamped(name: str) -> dict:
    data = case_dict(name)
    data.pop("damping", None)
    for component in data["string"]:
        component.pop("torsional_damping", None)
    return data


def torsion_table() -> None:
    print("\n### C4 torsional frequencies, Hz (undamped, 100 rpm)\n")
    freqs = {
        label: ds.modal(undamped(name), rpm=100, modes_per_type=7).frequencies("torsional")
        for label, name in list(C4_RUNS.items())[:3]
    }
    base = freqs["no tool"]
    print(line(["mode", *freqs, "TVS 7200 vs none, %", "TVS 5 vs none (same index), %"]))
    for i in range(7):
        cells = [i + 1] + [f"{f[i]:.5f}" for f in freqs.values()]
        cells.append(f"{100 * (freqs['TVS 7200 kN·m/rad'][i] / base[i] - 1):+.4f}")
        cells.append(f"{100 * (freqs['TVS 5 kN·m/rad'][i] / base[i] - 1):+.2f}")
        print(line(cells))


def c4_table() -> None:
    print("\n### C4 time runs (WOB 90 kN, 100 rpm)\n")
    print(line(["run", "depth, m", "lat. RMS, g", "lat. peak, g", "lat. peak, mm", "rpm min",
                "rpm max", "stick-slip", "tors. acc. RMS, rad/s²", "wall, s"]))
    for label, name in C4_RUNS.items():
        data = case_dict(name)
        data["simulation"]["probes"] = C4_PROBES
        result, wall = run(data)
        for row in probe_rows(result):
            print(line([label, f"{row['depth_m']:g}", f"{row['lateral_rms_g']:.4f}",
                        f"{row['lateral_peak_g']:.4f}", f"{row['lateral_peak_mm']:.3f}",
                        f"{row['rpm_min']:.1f}", f"{row['rpm_max']:.1f}",
                        f"{row['stick_slip']:.2f}", f"{row['torsional_acc_rms']:.2f}",
                        f"{wall:.1f}"]))
        print(line([f"({result.method}, Δt {result.dt_s:g} s, {result.steps} steps)"]))


def c5_table() -> None:
    print("\n### C5 time runs\n")
    print(line(["well", "depth, m", "lat. RMS, g", "lat. peak, g", "lat. peak, mm", "rpm min",
                "rpm max", "stick-slip", "tors. acc. RMS, rad/s²", "tors. acc. peak, rad/s²",
                "wall, s"]))
    for label, name in C5_RUNS.items():
        data = case_dict(name)
        total = ds.load_case(data).total_length
        data["simulation"]["probes"] = [*data["simulation"]["probes"], total - NEAR_BIT]
        result, wall = run(data)
        for row in probe_rows(result):
            print(line([label, f"{row['depth_m']:g}", f"{row['lateral_rms_g']:.4f}",
                        f"{row['lateral_peak_g']:.4f}", f"{row['lateral_peak_mm']:.3f}",
                        f"{row['rpm_min']:.1f}", f"{row['rpm_max']:.1f}",
                        f"{row['stick_slip']:.2f}", f"{row['torsional_acc_rms']:.2f}",
                        f"{row['torsional_acc_peak']:.1f}", f"{wall:.1f}"]))


def well_b_table() -> None:
    """Well B's critical speeds at the bit depths the dissertation names (drill pipe shortened)."""
    print("\n### Well B critical speeds at the dissertation's depths (±10 % margin)\n")
    print(line(["bit depth, m", "rpm", "torsional critical rpm", "axial critical rpm",
                "lateral (BHA) critical rpm", "within 10 %"]))
    collar = 280.0
    for depth, rpm in ((1550.0, 150.0), (1612.0, 135.0), (1630.0, 150.0)):
        data = case_dict("C5-B")
        data["string"][0]["length"] = depth - collar
        data["operation"]["rpm"] = rpm
        result = ds.modal(data, rpm=rpm, modes_per_type=6)
        crit = {
            kind: sorted({round(c, 1) for m in result.of_type(kind) for c in m.critical_rpm})
            for kind in ("torsional", "axial", "lateral")
        }
        near = [f"{kind} {c:g}" for kind, values in crit.items() for c in values
                if abs(c - rpm) <= 0.1 * rpm]
        print(line([f"{depth:g}", f"{rpm:g}", ", ".join(f"{c:g}" for c in crit["torsional"]),
                    ", ".join(f"{c:g}" for c in crit["axial"]),
                    ", ".join(f"{c:g}" for c in crit["lateral"]), "; ".join(near) or "none"]))


if __name__ == "__main__":
    statics_table()
    torsion_table()
    well_b_table()
    c4_table()
    c5_table()
