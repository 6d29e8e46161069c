"""Speed of the modal pipeline against a dense solve of the same matrices (one process).

1. Statics + assembly + the 30 lowest modes of a 3000 m string meshed to about 3000 DOFs, by
   drillstem's blocks and shift-invert Lanczos, against ``scipy.linalg.eigh`` on the dense full
   matrices of ``drillstem.assemble`` (target: ≥ 20× faster, same frequencies to 1e-6).
2. Assembly of 100 000 elements (target: < 1 s).

Run: ``python benchmarks/modal.py``. Prints the ratios; exits 1 if a target is missed.
"""

from __future__ import annotations

import os

# one BLAS thread for both sides: on a loaded 2-core machine OpenBLAS threads spin and make the
# dense baseline (and anything else) erratically slow; a fair ratio needs the same setting
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import sys  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402
import scipy.linalg as la  # noqa: E402

import drillstem as ds  # noqa: E402
from drillstem.analysis.build import full_system  # noqa: E402
from drillstem.analysis.eigen import undamped_modes  # noqa: E402
from drillstem.analysis.statics import static_state  # noqa: E402
from drillstem.case import load_case  # noqa: E402
from drillstem.fem import FEModel, build_mesh  # noqa: E402

MODES = 30


def string_case(pipe_element: float, collar_element: float) -> dict:
    return {
        "name": "3000 m benchmark string",
        "material": {"youngs_modulus": 2.1e11, "density": 7850},
        "string": [
            {
                "kind": "drill_pipe",
                "length": 2800.0,
                "od": 0.127,
                "id": 0.108,
                "element_length": pipe_element,
            },
            {
                "kind": "drill_collar",
                "length": 200.0,
                "od": 0.2032,
                "id": 0.0714,
                "element_length": collar_element,
            },
        ],
        "stabilizers": [{"distance_from_bit": 20.0}, {"distance_from_bit": 60.0}],
        "wellbore": {"diameter": 0.311},
        "fluid": {"model": "added-mass", "density": 1300.0},
        "operation": {"wob": 60e3, "rpm": 0.0},
    }


def drillstem_modes(case) -> np.ndarray:
    """Statics + assembly + the lowest MODES frequencies (Hz) over all blocks."""
    system = full_system(case)
    state = static_state(system)
    assert not state.buckled
    force = system.axial_force()
    freqs = []
    ka, ma, _ = system.axial_block()
    kt, mt, _ = system.torsion_block(force)
    kl, ml, _ = system.plane_block(force)
    for K, M, cons, multiplicity in (
        (ka, ma, system.axial_constraints(), 1),
        (kt, mt, system.torsion_constraints(), 1),
        (kl, ml, system.lateral_constraints(), 2),
    ):
        w2, _ = undamped_modes(cons.reduce(K), cons.reduce(M), MODES)
        freqs += list(np.repeat(np.sqrt(w2) / (2 * np.pi), multiplicity))
    return np.sort(freqs)[:MODES]


def dense_modes(case) -> tuple[np.ndarray, int, float]:
    system = ds.assemble(case)
    K = system.stiffness.toarray()
    M = system.mass.toarray()
    t0 = time.perf_counter()
    w2 = la.eigh(K, M, eigvals_only=True, subset_by_index=[0, MODES - 1])
    return np.sqrt(w2) / (2 * np.pi), K.shape[0], time.perf_counter() - t0


def best_of(fn, repeat: int = 5) -> float:
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def main() -> int:
    case = load_case(string_case(6.0, 6.0))
    ours = drillstem_modes(case)
    dense, n_dofs, t_dense = dense_modes(case)
    t_ours = best_of(lambda: drillstem_modes(case))
    error = np.max(np.abs(ours / dense - 1))
    ratio = t_dense / t_ours
    print(
        f"modal: {n_dofs} free DOFs; drillstem {t_ours * 1e3:.1f} ms (statics+assembly+solve), "
        f"dense eigh {t_dense * 1e3:.0f} ms (solve only): {ratio:.0f}x; "
        f"max relative difference of the {MODES} frequencies {error:.1e}"
    )
    big = load_case(string_case(0.029, 0.029))  # 2800/0.029 + 200/0.029 ≈ 103 000 elements
    mesh = build_mesh(big)

    def assembly():
        fe = FEModel(mesh)
        fe.axial()
        fe.torsion(np.zeros(mesh.n_elements), np.zeros(mesh.n_elements))
        fe.plane_stiffness()
        fe.plane_mass()
        fe.plane_geometric(np.ones(mesh.n_elements), np.ones(mesh.n_elements))
        fe.lateral_gyroscopic()

    t_asm = best_of(assembly, repeat=3)
    print(
        f"assembly: {mesh.n_elements} elements (axial, torsion, bending K, M, K_G, G) in "
        f"{t_asm:.2f} s"
    )
    ok = ratio >= 20 and error <= 1e-6 and t_asm < 1.0
    print("targets met" if ok else "TARGET MISSED")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
