"""Time-domain simulation about the static state (MODEL.md §10).

The linearised blocks do not couple (MODEL.md §5.5), but the forcing does, one way: the
unbalance and the bit's axial excitation follow each node's own rotation angle
ψ = ∫Ω dt + θ + α. So the torsional block (with the non-linear torque on bit) is integrated
first, then the lateral block (both planes, gyroscopic) and the axial block with forces built
from the torsional history, on the same time grid.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import scipy.sparse as sp

from ..case.errors import CaseError
from ..case.loader import load_case
from ..case.model import Case
from .excitation import bit_excitation_kind, unbalance_sources
from .integrators import AUTO_FRACTION, Solution, central_difference_limit, integrate
from .modal import RPM_TO_RAD_S
from .statics import static_state
from .system import StringSystem, full_system

G0 = 9.80665  # m/s² per g
#: severity thresholds of MODEL.md §12 (a value equal to a threshold is in the higher class)
LATERAL_PEAK_CLASSES = ((15.0, "normal"), (35.0, "moderate"), (math.inf, "severe"))
LATERAL_RMS_CLASSES = ((2.5, "normal"), (math.inf, "severe"))
STICK_SLIP_CLASSES = ((0.5, "low"), (1.0, "moderate"), (math.inf, "severe"))
RAMP_REFACTOR = 0.1  # refactor when Ω moves by more than this fraction of Ω_f


def classify(value: float, classes) -> str:
    """The class of ``value`` (a value on a threshold belongs to the higher class)."""
    for limit, name in classes:
        if value < limit:
            return name
    return classes[-1][1]


@dataclass
class ProbeSeries:
    """Time series at one depth: lateral displacement (m) and acceleration (g), rotary speed
    (rpm) and torsional acceleration (rad/s²)."""

    depth_m: float
    lateral_m: np.ndarray
    lateral_g: np.ndarray
    rpm: np.ndarray
    torsional_acceleration: np.ndarray

    def summary(self, mask: np.ndarray, surface_rpm: float) -> dict:
        lat = self.lateral_g[mask]
        rpm = self.rpm[mask]
        rms = float(np.sqrt(np.mean(lat**2))) if lat.size else 0.0
        peak = float(np.max(lat)) if lat.size else 0.0
        ss = float((rpm.max() - rpm.min()) / surface_rpm) if rpm.size and surface_rpm else 0.0
        return {
            "depth_m": self.depth_m,
            "lateral_rms_g": rms,
            "lateral_peak_g": peak,
            "rpm_min": float(rpm.min()) if rpm.size else 0.0,
            "rpm_max": float(rpm.max()) if rpm.size else 0.0,
            "stick_slip": ss,
            "stick_slip_class": classify(ss, STICK_SLIP_CLASSES),
            "lateral_rms_class": classify(rms, LATERAL_RMS_CLASSES),
            "lateral_peak_class": classify(peak, LATERAL_PEAK_CLASSES),
        }


@dataclass
class SimulationResult:
    case_name: str
    method: str
    dt_s: float
    steps: int
    t: np.ndarray
    probes: list[ProbeSeries]
    summary_start_s: float
    surface_rpm: float
    warnings: list[str] = field(default_factory=list)

    @property
    def summary_mask(self) -> np.ndarray:
        return self.t >= self.summary_start_s - 1e-12

    def to_dict(self) -> dict:
        """The JSON of ``drillstem simulate --json``."""
        mask = self.summary_mask
        return {
            "method": self.method,
            "dt_s": self.dt_s,
            "steps": self.steps,
            "probes": [p.summary(mask, self.surface_rpm) for p in self.probes],
        }

    def to_frame(self):
        """Time series, one column per probe and quantity (units in the names)."""
        import pandas as pd

        data = {"time_s": self.t}
        for p in self.probes:
            tag = f"{p.depth_m:g}m"
            data[f"lateral_m_{tag}"] = p.lateral_m
            data[f"lateral_g_{tag}"] = p.lateral_g
            data[f"rpm_{tag}"] = p.rpm
            data[f"torsional_acceleration_rad_s2_{tag}"] = p.torsional_acceleration
        return pd.DataFrame(data)

    def write(self, path: str | Path) -> Path:
        """Write the time series to ``.csv`` or ``.parquet`` atomically."""
        from .._atomic import write_atomically

        target = Path(path)
        frame = self.to_frame()
        if target.suffix.lower() == ".csv":
            return write_atomically(target, lambda p: frame.to_csv(p, index=False))
        if target.suffix.lower() == ".parquet":
            try:
                import pyarrow  # noqa: F401
            except ImportError:
                raise CaseError(
                    "--out: writing .parquet needs pyarrow (pip install pyarrow); use .csv"
                ) from None
            return write_atomically(target, lambda p: frame.to_parquet(p, index=False))
        raise CaseError(f"--out: {target.name!r} — expected a .csv or .parquet file")

    def plot(self, path=None):
        from .plots import plot_simulation

        return plot_simulation(self, path=path)


def _speed_profile(rpm: float, spin_up: float):
    """Ω(t) (rad/s), Ω̇(t) and ∫Ω dt of a linear ramp over ``spin_up`` s to ``rpm``."""
    final = rpm * RPM_TO_RAD_S

    def omega(t):
        return final * np.minimum(np.asarray(t) / spin_up, 1.0) if spin_up > 0 else final + 0 * t

    def omega_dot(t):
        t = np.asarray(t)
        return np.where(t < spin_up, final / spin_up, 0.0) if spin_up > 0 else 0 * t

    def angle(t):
        t = np.asarray(t, float)
        if spin_up <= 0:
            return final * t
        ramp = 0.5 * final * np.minimum(t, spin_up) ** 2 / spin_up
        return ramp + final * np.maximum(t - spin_up, 0.0)

    return omega, omega_dot, angle


def _torque_law(case: Case, omega):
    """The torque-on-bit law F(t, θ_bit, θ̇_bit) → (N·m, dF/dθ̇) and a description."""
    sim = case.simulation
    tob = sim.torque_on_bit
    if tob is None:
        return None
    if tob.model == "constant":
        if tob.value is None:
            raise CaseError("simulation.torque_on_bit.value: a constant torque needs a value (N·m)")
        value = tob.value
        return lambda t, x, v: (-value, 0.0)
    if tob.model == "series":
        if tob.file is None:
            raise CaseError(
                "simulation.torque_on_bit.file: a series needs a CSV file (time_s, torque_nm)"
            )
        path = Path(tob.file)
        if not path.is_absolute() and case.source_dir is not None:
            path = case.source_dir / path
        try:
            data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
        except (OSError, ValueError) as exc:
            raise CaseError(
                f"simulation.torque_on_bit.file: cannot read {str(path)!r} ({exc})"
            ) from None
        if data.shape[1] < 2 or np.any(np.diff(data[:, 0]) <= 0):
            raise CaseError(
                "simulation.torque_on_bit.file: expected two columns time_s, "
                "torque_nm with increasing times"
            )
        times, torques = data[:, 0], data[:, 1]
        return lambda t, x, v: (-float(np.interp(t, times, torques)), 0.0)
    radius = tob.bit_radius or (case.bit.diameter / 2 if case.bit.diameter else None)
    if radius is None:
        raise CaseError("simulation.torque_on_bit.bit_radius: give it or bit.diameter")
    wob = case.operation.wob
    r_eff = 2 * radius / 3
    mu_s, mu_d = tob.static_friction, tob.dynamic_friction
    w_s = tob.decay_rpm * RPM_TO_RAD_S
    w_e = tob.regularization_rpm * RPM_TO_RAD_S

    def law(t, x, v):
        w = float(omega(t)) + v
        decay = math.exp(-abs(w) / w_s)
        mu = mu_d + (mu_s - mu_d) * decay
        dmu = -(mu_s - mu_d) / w_s * math.copysign(1.0, w) * decay
        th = math.tanh(w / w_e)
        value = -wob * r_eff * mu * th
        slope = -wob * r_eff * (dmu * th + mu * (1 - th * th) / w_e)
        return value, slope

    return law


def _probe_nodes(system: StringSystem, depths: list[float]) -> list[int]:
    return [int(np.argmin(np.abs(system.mesh.x - d))) for d in depths]


def simulate(case: Case | dict | str, *, progress=None) -> SimulationResult:
    """Run the case's ``simulation`` section; returns time series and summaries at the probes."""
    case = load_case(case)
    sim = case.simulation
    if sim is None:
        raise CaseError("simulation: the case has no simulation section (CASEFILE.md)")
    system = full_system(case)
    state = static_state(system)
    if state.buckled:
        raise CaseError(
            f"operation.wob: the string is buckled at {case.operation.wob:.0f} N (buckling WOB "
            f"{state.buckling_wob_n:.0f} N); a time run needs a WOB below it"
        )
    warnings = list(state.warnings)
    force = system.axial_force()
    rpm = case.operation.rpm
    omega, omega_dot, angle = _speed_profile(rpm, sim.spin_up)
    # blocks, reduced
    kt, mt, ct = system.torsion_block(force)
    ct_cons = system.torsion_constraints()
    Kt, Mt, Ct = (ct_cons.reduce(a) for a in (kt, mt, ct))
    kl, ml, dl = system.lateral_block(force, 0.0)
    cl_cons = system.lateral_constraints(planes=2)
    G1 = cl_cons.reduce(system.fe.lateral_gyroscopic())
    Kl, Ml, Cl = (cl_cons.reduce(a) for a in (kl, ml, dl))
    ka, ma, ca = system.axial_block()
    ca_cons = system.axial_constraints()
    Ka, Ma, Ca = (ca_cons.reduce(a) for a in (ka, ma, ca))
    blocks = [(Kt, Mt), (Ka, Ma), (Kl, Ml)]
    if sim.dt == "auto":
        limits = [central_difference_limit(K, M) for K, M in blocks if K.shape[0]]
        dt = AUTO_FRACTION * min(limits)
    else:
        dt = sim.dt
    every = max(1, int(round(sim.output_interval / dt)))
    duration = sim.duration
    method = sim.method
    # 1. torsion, every step kept (it drives the other blocks)
    n_t = Kt.shape[0]
    inertia = -(Mt @ np.ones(n_t))
    bit_free = ct_cons.free.tolist()
    j_bit = bit_free.index(system.bit_node) if system.bit_node in bit_free else None
    law = _torque_law(case, omega)
    if law is not None and j_bit is None:
        raise CaseError(
            "simulation.torque_on_bit: the bit twist is fixed (boundary.bit.torsion); "
            "a torque on a fixed DOF does nothing"
        )

    def torsion_force(t, x, v):
        return inertia * float(omega_dot(t))

    tors = integrate(
        Mt,
        Ct,
        Kt,
        torsion_force,
        np.zeros(n_t),
        np.zeros(n_t),
        duration=duration,
        dt=dt,
        method=method,
        output_every=1,
        nonlinear_dof=j_bit if law is not None else None,
        nonlinear_force=law,
        progress=_scaled(progress, 0.0, 0.4),
    )
    t_all = tors.t
    theta = np.zeros((len(t_all), system.mesh.n_nodes))
    theta_v = np.zeros_like(theta)
    theta_a = np.zeros_like(theta)
    theta[:, ct_cons.free], theta_v[:, ct_cons.free], theta_a[:, ct_cons.free] = (
        tors.x,
        tors.v,
        tors.a,
    )

    def index(t):
        return min(int(round(t / tors.dt)), len(t_all) - 1)

    # 2. lateral: unbalance following each node's rotation, gyroscopic at the final speed with
    # the ramp's difference on the right-hand side (refactored in steps of 10 % of Ω_f)
    me_elem, phase, node_me = unbalance_sources(system)
    pattern = system.fe.plane_load_pattern
    ne = system.mesh.n_elements
    elem_idx = 2 * np.arange(ne)[:, None] + np.arange(4)[None, :]
    n_nodes = system.mesh.n_nodes
    free_l = cl_cons.free

    def unbalance(t):
        i = index(t)
        base = float(angle(t))
        w0, a0 = float(omega(t)), float(omega_dot(t))
        psi_n = base + theta[i] + np.angle(node_me)
        dpsi_n = w0 + theta_v[i]
        ddpsi_n = a0 + theta_a[i]
        amp_n = np.abs(node_me)
        fv = amp_n * (dpsi_n**2 * np.cos(psi_n) + ddpsi_n * np.sin(psi_n))
        fw = amp_n * (dpsi_n**2 * np.sin(psi_n) - ddpsi_n * np.cos(psi_n))
        th_e = 0.5 * (theta[i][:-1] + theta[i][1:])
        dth_e = 0.5 * (theta_v[i][:-1] + theta_v[i][1:])
        ddth_e = 0.5 * (theta_a[i][:-1] + theta_a[i][1:])
        psi_e = base + th_e + phase
        dpsi_e, ddpsi_e = w0 + dth_e, a0 + ddth_e
        pe_v = me_elem * (dpsi_e**2 * np.cos(psi_e) + ddpsi_e * np.sin(psi_e))
        pe_w = me_elem * (dpsi_e**2 * np.sin(psi_e) - ddpsi_e * np.cos(psi_e))
        plane_v = np.zeros(2 * n_nodes)
        plane_w = np.zeros(2 * n_nodes)
        np.add.at(plane_v, elem_idx.ravel(), (pattern * pe_v[:, None]).ravel())
        np.add.at(plane_w, elem_idx.ravel(), (pattern * pe_w[:, None]).ravel())
        plane_v[0::2] += fv
        plane_w[0::2] += fw
        out = np.zeros(4 * n_nodes)
        out[0::4], out[1::4] = plane_v[0::2], plane_v[1::2]
        out[2::4], out[3::4] = plane_w[0::2], plane_w[1::2]
        return out[free_l]

    has_lateral_load = bool(np.any(me_elem) or np.any(node_me))
    final = rpm * RPM_TO_RAD_S
    lat = _piecewise_gyroscopic(
        Ml,
        Cl,
        Kl,
        G1,
        unbalance if has_lateral_load else None,
        omega,
        final,
        sim.spin_up,
        duration,
        dt,
        method,
        every,
        progress,
    )
    if not has_lateral_load:
        warnings.append("no lateral excitation (no eccentricity, no IVS): lateral response is zero")
    # 3. axial: bit excitation
    kind = bit_excitation_kind(system)
    n_a = Ka.shape[0]
    axial_force = None
    if kind is not None:
        exc = sim.bit_excitation
        bit = system.bit_node
        order = exc.order
        if kind == "displacement":
            cols = [sp.csr_matrix(A)[ca_cons.free][:, [bit]].toarray()[:, 0] for A in (ka, ma, ca)]

            def axial_force(t, x, v):
                i = index(t)
                psi = float(angle(t)) + theta[i, bit]
                dpsi = float(omega(t)) + theta_v[i, bit]
                ddpsi = float(omega_dot(t)) + theta_a[i, bit]
                s, c = math.sin(order * psi), math.cos(order * psi)
                u = exc.amplitude * s
                du = exc.amplitude * order * c * dpsi
                ddu = exc.amplitude * order * (c * ddpsi - order * s * dpsi**2)
                return -(cols[0] * u + cols[1] * ddu + cols[2] * du)
        else:
            j = ca_cons.free.tolist().index(bit)
            unit = np.zeros(n_a)
            unit[j] = 1.0

            def axial_force(t, x, v):
                i = index(t)
                psi = float(angle(t)) + theta[i, bit]
                return unit * case.operation.wob * exc.amplitude * math.sin(order * psi)

    ax = integrate(
        Ma,
        Ca,
        Ka,
        axial_force,
        np.zeros(n_a),
        np.zeros(n_a),
        duration=duration,
        dt=dt,
        method=method,
        output_every=every,
        progress=_scaled(progress, 0.8, 1.0),
    )
    # outputs at the probes (the bit always)
    depths = list(sim.probes)
    if not any(abs(d - case.total_length) < 1e-6 for d in depths):
        depths.append(case.total_length)
    nodes = _probe_nodes(system, depths)
    t = ax.t
    n_out = min(len(t), len(lat.t))
    t = t[:n_out]
    pick = np.minimum(np.arange(len(t)) * every, len(t_all) - 1)
    lat_full = {}
    for name, arr in (("x", lat.x), ("a", lat.a)):
        full = np.zeros((len(t), 4 * n_nodes))
        full[:, free_l] = arr[:n_out]
        lat_full[name] = full
    probes = []
    for depth, node in zip(depths, nodes, strict=True):
        v, w = lat_full["x"][:, 4 * node], lat_full["x"][:, 4 * node + 2]
        av, aw = lat_full["a"][:, 4 * node], lat_full["a"][:, 4 * node + 2]
        speed = (omega(t) + theta_v[pick, node]) / RPM_TO_RAD_S
        accel = omega_dot(t) + theta_a[pick, node]
        probes.append(
            ProbeSeries(
                float(depth),
                np.hypot(v, w),
                np.hypot(av, aw) / G0,
                np.asarray(speed, float),
                np.asarray(accel, float),
            )
        )
    start = sim.summary_start if sim.summary_start is not None else sim.spin_up
    if start >= duration:
        raise CaseError(
            f"simulation.summary_start: {start:g} s is not before the end of the run "
            f"({duration:g} s)"
        )
    steps = tors.steps
    return SimulationResult(
        case.name, method, float(tors.dt), steps, t, probes, start, rpm, warnings
    )


def _scaled(progress, lo: float, hi: float):
    if progress is None:
        return None
    return lambda f: progress(lo + (hi - lo) * f)


def _piecewise_gyroscopic(
    M, C, K, G1, unbalance, omega, final, spin_up, duration, dt, method, every, progress
) -> Solution:
    """Integrate the lateral block with G factorised at a speed within 10 % of Ω(t).

    Segments are whole multiples of the output interval, so each restarts from a stored state.
    """
    n = K.shape[0]
    has_g = G1.nnz > 0 and final != 0
    # segment boundaries: during the ramp, every time Ω moves by 10 % of Ω_f
    if has_g and spin_up > 0:
        pieces = max(1, math.ceil(1.0 / RAMP_REFACTOR))
        steps_ramp = max(1, round(min(spin_up, duration) / dt))
        edges = sorted({every * round(k * steps_ramp / pieces / every) for k in range(pieces + 1)})
    else:
        edges = [0]
    total_steps = max(1, math.ceil(duration / dt - 1e-9))
    total_steps = every * math.ceil(total_steps / every)
    edges = [e for e in edges if e < total_steps] + [total_steps]
    xs, vs, as_, ts = [], [], [], []
    x0 = np.zeros(n)
    v0 = np.zeros(n)
    offset = 0.0
    for k, (s0, s1) in enumerate(zip(edges[:-1], edges[1:], strict=True)):
        t0 = s0 * dt
        t_mid = 0.5 * (s0 + s1) * dt
        spin = float(omega(min(t_mid, spin_up))) if spin_up > 0 else final
        if not has_g:
            spin = 0.0
        D = C + spin * G1 if has_g else C

        def force(t, x, v, t0=t0, spin=spin):
            tt = t + t0
            f = unbalance(tt) if unbalance is not None else np.zeros(n)
            if has_g:
                f = f - (float(omega(tt)) - spin) * (G1 @ v)
            return f

        seg = integrate(
            M,
            D,
            K,
            force,
            x0,
            v0,
            duration=(s1 - s0) * dt,
            dt=dt,
            method=method,
            output_every=every,
            progress=_scaled(progress, 0.4 + 0.4 * s0 / total_steps, 0.4 + 0.4 * s1 / total_steps),
        )
        start = 0 if k == 0 else 1
        xs.append(seg.x[start:])
        vs.append(seg.v[start:])
        as_.append(seg.a[start:])
        ts.append(seg.t[start:] + t0)
        x0, v0 = seg.x[-1], seg.v[-1]
        offset = t0
    del offset
    return Solution(
        np.concatenate(ts),
        np.concatenate(xs),
        np.concatenate(vs),
        np.concatenate(as_),
        dt,
        total_steps,
        method,
    )
