"""Minimum curvature against exact circular arcs, welleng, and the stations' own formulas."""

import numpy as np
import pytest

from drillstem.well.trajectory import DEG, Trajectory, unit_tangent


def arc_stations(radius, kickoff, build_to_deg, count, azimuth_deg=30.0):
    """Stations on a vertical-plane circular build from vertical at ``kickoff`` (exact path)."""
    md_arc = np.linspace(0.0, radius * build_to_deg * DEG, count)
    md = np.concatenate([[0.0], kickoff + md_arc])
    inc = np.concatenate([[0.0], md_arc / radius / DEG])
    azi = np.full(len(md), azimuth_deg)
    return md, inc, azi


def exact_arc_position(radius, kickoff, md, azimuth_deg=30.0):
    """TVD, north, east of the point at ``md`` on that build (exact)."""
    s = np.asarray(md, float)
    theta = np.clip(s - kickoff, 0.0, None) / radius
    tvd = np.where(s < kickoff, s, kickoff + radius * np.sin(theta))
    horizontal = np.where(s < kickoff, 0.0, radius * (1 - np.cos(theta)))
    a = azimuth_deg * DEG
    return np.stack([tvd, horizontal * np.cos(a), horizontal * np.sin(a)], axis=-1)


def test_circular_arc_is_reproduced_at_stations_and_between_them():
    # 3°/30 m build (R = 573 m) to 60°, sampled at uneven station counts: exact to round-off
    radius = 30.0 / (3.0 * DEG)
    for count in (2, 5, 17):
        md, inc, azi = arc_stations(radius, 400.0, 60.0, count)
        path = Trajectory.from_degrees(md, inc, azi)
        assert np.allclose(path.station_position, exact_arc_position(radius, 400.0, md), atol=1e-9)
        probe = np.linspace(0.0, md[-1], 233)
        points = path.at(probe)
        assert np.allclose(points.position, exact_arc_position(radius, 400.0, probe), atol=1e-9)
        on_arc = probe > 400.0 + 1e-6
        assert np.allclose(points.curvature[on_arc], 1.0 / radius, rtol=1e-12)
        assert np.allclose(points.dls_deg_per_30m[on_arc], 3.0, rtol=1e-12)
        theta = (probe[on_arc] - 400.0) / radius
        assert np.allclose(points.inclination[on_arc], theta, atol=1e-12)


def test_arc_in_a_tilted_plane_is_exact_too():
    # a circle through the tangent (0,0,1)-ish plane: build and turn at once
    radius = 800.0
    t0 = unit_tangent(np.array([20 * DEG]), np.array([10 * DEG]))[0]
    normal = np.cross(t0, np.array([0.3, 0.5, -0.2]))
    normal -= np.dot(normal, t0) * t0
    normal /= np.linalg.norm(normal)
    s = np.linspace(0, 900.0, 7)
    tangents = np.cos(s / radius)[:, None] * t0 + np.sin(s / radius)[:, None] * normal
    positions = radius * (
        np.sin(s / radius)[:, None] * t0 + (1 - np.cos(s / radius))[:, None] * normal
    )
    inc = np.arctan2(np.hypot(tangents[:, 1], tangents[:, 2]), tangents[:, 0])
    azi = np.mod(np.arctan2(tangents[:, 2], tangents[:, 1]), 2 * np.pi)
    path = Trajectory(s, inc, azi)
    assert np.allclose(path.station_position, positions, atol=1e-9)
    mid = 0.5 * (s[:-1] + s[1:])
    exact_mid = radius * (
        np.sin(mid / radius)[:, None] * t0 + (1 - np.cos(mid / radius))[:, None] * normal
    )
    assert np.allclose(path.at(mid).position, exact_mid, atol=1e-9)
    # the principal normal points to the centre of the circle
    expected_n = -np.sin(mid / radius)[:, None] * t0 + np.cos(mid / radius)[:, None] * normal
    assert np.allclose(path.at(mid).normal, expected_n, atol=1e-9)


def test_small_doglegs_use_the_series_and_stay_continuous():
    md = np.array([0.0, 100.0, 200.0, 300.0])
    inc = np.array([0.0, 1e-7, 2e-7, 0.5])  # degrees: tiny doglegs, then a real one
    path = Trajectory.from_degrees(md, inc, np.zeros(4))
    probe = np.linspace(0, 300, 61)
    tvd = path.tvd(probe)
    assert np.all(np.diff(tvd) > 0)
    assert abs(path.tvd([200.0])[0] - 200.0) < 1e-9


def test_dogleg_severity_of_a_station_pair():
    # β from the two tangents; DLS = β · 30 / Δs
    path = Trajectory.from_degrees([0.0, 1000.0, 1100.0], [0.0, 10.0, 14.0], [0.0, 40.0, 50.0])
    t1, t2 = unit_tangent(np.array([10 * DEG, 14 * DEG]), np.array([40 * DEG, 50 * DEG]))
    beta = np.arccos(np.clip(t1 @ t2, -1, 1))
    assert path.station_dls_deg_per_30m[2] == pytest.approx(beta / DEG * 30 / 100, rel=1e-9)
    # the classic arccos formula agrees at this size of dogleg
    i1, i2, a1, a2 = 10 * DEG, 14 * DEG, 40 * DEG, 50 * DEG
    classic = np.arccos(np.cos(i2 - i1) - np.sin(i1) * np.sin(i2) * (1 - np.cos(a2 - a1)))
    assert beta == pytest.approx(classic, rel=1e-9)


def test_tie_in_is_added_at_surface():
    path = Trajectory.from_degrees([150.0, 300.0], [0.0, 10.0], [20.0, 20.0])
    assert path.md[0] == 0.0 and path.last_md == 300.0
    assert path.tvd([150.0])[0] == pytest.approx(150.0)


def test_tool_face_high_side_build_and_right_turn():
    build = Trajectory.from_degrees([0, 500, 800], [30, 30, 40], [0, 0, 0])
    face = build.at([700.0]).tool_face[0]
    assert face == pytest.approx(0.0, abs=1e-9)
    turn = Trajectory.from_degrees([0, 500, 800], [90, 90, 90], [0, 0, 20])
    assert turn.at([700.0]).tool_face[0] == pytest.approx(np.pi / 2, abs=1e-9)
    drop = Trajectory.from_degrees([0, 500, 800], [30, 30, 20], [0, 0, 0])
    assert abs(drop.at([700.0]).tool_face[0]) == pytest.approx(np.pi, abs=1e-9)


def test_against_welleng_minimum_curvature():
    welleng = pytest.importorskip("welleng")
    md = [0.0, 300.0, 600.0, 900.0, 1500.0, 2200.0]
    inc = [0.0, 0.0, 9.0, 27.0, 45.0, 45.0]
    azi = [0.0, 0.0, 120.0, 130.0, 135.0, 135.0]
    survey = welleng.survey.Survey(md=md, inc=inc, azi=azi)
    path = Trajectory.from_degrees(md, inc, azi)
    ours = path.station_position
    assert np.allclose(ours[:, 0], survey.z, atol=1e-6)
    assert np.allclose(ours[:, 1], survey.y, atol=1e-6)
    assert np.allclose(ours[:, 2], survey.x, atol=1e-6)
