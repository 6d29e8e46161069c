"""The ROP models of the operating window: Warren / Hareland–Nygaard and Bourgoyne–Young,
each calibrated on a log interval or with given constants (PERFORMANCE.md)."""

from __future__ import annotations

import numpy as np

from ..case.errors import CaseError


def _warren_model(constants, calibration_frame, frame, ucs, ucs_zone, bit, wear, f_hyd, rock):
    """Warren / Hareland–Nygaard: (rows → m/s, grid → m/s, calibration dict or None)."""
    from ..field_data.performance import calibrate_warren, warren_rop

    calibration = None
    if "calibrate" in constants:
        cf = calibration_frame()
        cal_ucs = rock.rows(cf)
        fit = calibrate_warren(
            cf["rop"].to_numpy(),
            cf["wob"].to_numpy(),
            cf["rpm_surface"].to_numpy(),
            np.asarray(cal_ucs),
            bit,
            wear=wear,
            f_hyd=f_hyd,
        )
        a, b, c = (fit.constants[k] for k in ("a", "b", "c"))
        calibration = fit.to_dict()
    else:
        try:
            a, b, c = (float(constants[k]) for k in ("a", "b", "c"))
        except KeyError:
            raise CaseError(
                "window.rop_constants: give {a, b, c} or {calibrate: {top, bottom}}"
            ) from None

    def rows(f):
        return warren_rop(
            f["wob"].to_numpy(),
            f["rpm_surface"].to_numpy(),
            np.asarray(ucs),
            bit,
            a,
            b,
            c,
            wear=wear,
            f_hyd=f_hyd,
        )

    def grid(w, n):
        return warren_rop(w, n, ucs_zone, bit, a, b, c, wear=wear, f_hyd=f_hyd)

    return rows, grid, calibration


#: Bourgoyne–Young terms held at 0 by default in a zone calibration: over one interval the depth,
#: pore-pressure, tooth-wear and jet terms barely vary and are absorbed in a1
BY_FIXED_DEFAULT = {"a2": 0.0, "a3": 0.0, "a4": 0.0, "a7": 0.0, "a8": 0.0}


def _bourgoyne_young_model(case, constants, calibration_frame, frame, bit, wear, depth_mid):
    """Bourgoyne–Young: (rows → m/s, grid → m/s, calibration dict or None, notes).

    Pore gradient (``rop_constants.pore_gradient``, kg/m³, default 1030: normally pressured) and
    the threshold WOB per inch (``threshold_wob_per_in``, N/m, default 0) are given; the ECD and
    the jet impact force come from the case's hydraulics (the fluid density and 0 without it);
    the tooth wear is ``bit_wear`` / 8.
    """
    from ..field_data.performance import bourgoyne_young_rop, calibrate_bourgoyne_young
    from ..hydraulics.profile import hydraulics

    notes = []
    pore = float(constants.get("pore_gradient", 1030.0))
    threshold = float(constants.get("threshold_wob_per_in", 0.0))
    tooth = wear / 8.0
    try:
        hyd = hydraulics(case)

        def ecd(depth):
            return hyd.ecd(np.minimum(depth, case.total_length))

        jet = hyd.bit.impact_force_n
    except CaseError as exc:
        density = case.fluid.density or 1000.0

        def ecd(depth):
            return np.full(np.shape(depth), density, dtype=float)

        jet = 0.0
        notes.append(f"Bourgoyne–Young without hydraulics ({exc}): ECD = mud density, no jet")
    names = ("a1", "a2", "a3", "a4", "a5", "a6", "a7", "a8")
    calibration = None
    if "calibrate" in constants:
        cf = calibration_frame()
        depth = cf.index.to_numpy(dtype=float)
        fixed = dict(constants.get("fixed", BY_FIXED_DEFAULT))
        fit = calibrate_bourgoyne_young(
            cf["rop"].to_numpy(),
            depth,
            pore,
            ecd(depth),
            bit,
            cf["wob"].to_numpy(),
            cf["rpm_surface"].to_numpy(),
            tooth,
            jet,
            threshold,
            fixed=fixed,
        )
        coeffs = [fit.constants[k] for k in names]
        calibration = fit.to_dict()
    else:
        try:
            coeffs = [float(constants[k]) for k in names]
        except KeyError:
            raise CaseError(
                "window.rop_constants: give a1…a8 or {calibrate: {top, bottom}}"
            ) from None

    def rows(f):
        depth = f.index.to_numpy(dtype=float)
        return bourgoyne_young_rop(
            depth,
            pore,
            ecd(depth),
            bit,
            f["wob"].to_numpy(),
            f["rpm_surface"].to_numpy(),
            tooth,
            jet,
            threshold,
            *coeffs,
        )

    def grid(w, n):
        return bourgoyne_young_rop(
            depth_mid,
            pore,
            float(ecd(np.array([depth_mid]))[0]),
            bit,
            w,
            n,
            tooth,
            jet,
            threshold,
            *coeffs,
        )

    return rows, grid, calibration, notes
