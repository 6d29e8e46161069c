"""Mesh, sparse assembly and constraints."""

import numpy as np
import scipy.sparse as sp

from drillstem.case import load_case
from drillstem.fem import FEModel, build_mesh


def _case(**over):
    data = {
        "string": [
            {"kind": "drill_pipe", "length": 95.0, "od": 0.127, "id": 0.108, "element_length": 10},
            {
                "kind": "torsional_vibration_sub",
                "length": 3.0,
                "od": 0.216,
                "id": 0.054,
                "torsional_stiffness": 5e3,
            },
            {"kind": "drill_collar", "length": 20.0, "od": 0.2, "id": 0.07, "element_length": 3},
            {
                "kind": "imbalance_vibration_sub",
                "length": 3.0,
                "od": 0.203,
                "id": 0.06,
                "unbalance_mass": 1500,
                "offset_y": 0.03,
                "offset_z": 0.01,
            },
            {"kind": "drill_collar", "length": 9.0, "od": 0.2, "id": 0.07, "element_length": 3},
        ],
        "stabilizers": [{"depth": 47.3}, {"distance_from_bit": 4.0}],
        "wellbore": {"diameter": 0.3, "casing": [{"shoe_depth": 33.0, "id": 0.4}]},
    }
    data.update(over)
    return load_case(data)


def test_forced_nodes_and_element_lengths():
    case = _case()
    mesh = build_mesh(case)
    for depth in (0, 95, 98, 118, 119.5, 121, 130, 47.3, 126.0, 33.0):
        assert np.min(np.abs(mesh.x - depth)) < 1e-9, depth
    lengths = mesh.length
    for i, comp in enumerate(case.string):
        in_comp = lengths[mesh.component == i]
        assert np.isclose(in_comp.sum(), comp.length)
        if comp.kind == "torsional_vibration_sub":
            assert len(in_comp) == 1
        elif comp.kind == "imbalance_vibration_sub":
            assert len(in_comp) == 2 and np.isclose(in_comp[0], in_comp[1])
        else:
            assert np.all(in_comp <= comp.mesh_length + 1e-9)
    ivs_node = mesh.node_at(119.5)
    assert mesh.point_mass[ivs_node] == 1500
    assert np.isclose(mesh.point_polar[ivs_node], 1500 * (0.03**2 + 0.01**2))


def test_refined_mesh_halves_elements():
    case = _case()
    assert build_mesh(case, refine=2).n_elements > 1.9 * build_mesh(case).n_elements - 4


def test_assembled_plane_matrices_symmetric_banded():
    mesh = build_mesh(_case())
    fe = FEModel(mesh, theory="timoshenko")
    K, M = fe.plane_stiffness(), fe.plane_mass()
    for A in (K, M):
        assert abs(A - A.T).max() < 1e-9 * abs(A).max()
        coo = sp.coo_matrix(A)
        assert np.max(np.abs(coo.row - coo.col)) <= 3
    G = fe.lateral_gyroscopic()
    assert abs(G + G.T).max() < 1e-12 * abs(G).max()  # skew-symmetric
    # total translational mass equals the steel mass (+ IVS) of the string
    ones = np.zeros(K.shape[0])
    ones[0::2] = 1.0
    steel = np.sum(mesh.rho * mesh.area * mesh.length) + mesh.point_mass.sum()
    assert np.isclose(ones @ (M @ ones), steel, rtol=1e-12)


def test_series_spring_of_tvs_in_torsional_stiffness():
    mesh = build_mesh(_case())
    K, _, _ = FEModel(mesh).torsion()
    e = int(np.flatnonzero(mesh.series_torsion < np.inf)[0])
    body = mesh.G[e] * mesh.polar[e] / mesh.length[e]
    expected = 1 / (1 / 5e3 + 1 / body)
    # the element's own contribution is the off-diagonal entry
    assert np.isclose(-K[e, e + 1], expected, rtol=1e-12)


def test_coinciding_forced_points_make_one_node():
    case = _case(
        stabilizers=[{"depth": 47.3}, {"depth": 47.3 + 1e-9}], simulation={"probes": [47.3, 126.0]}
    )
    mesh = build_mesh(case)
    assert np.all(mesh.length > 1e-3)
