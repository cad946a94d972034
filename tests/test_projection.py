"""Tests of the stereographic projection of S^3 into R^3."""

import numpy as np
import pytest
from hypothesis import given
from numpy.testing import assert_allclose

import quatlib
from conftest import unit_quaternions, random_unit_quaternions


def test_identity_goes_to_the_origin():
    assert_allclose(quatlib.stereographic(quatlib.identity()), [0, 0, 0])


def test_rotation_lands_at_axis_times_tan_quarter_angle(rng):
    axes = rng.normal(size=(100, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    angles = rng.uniform(0, 2 * np.pi - 0.1, size=100)
    points = quatlib.stereographic(quatlib.from_axis_angle(axes, angles))
    assert_allclose(points, axes * np.tan(angles / 4)[:, None], atol=1e-12)


def test_half_turns_land_on_the_unit_sphere(rng):
    q = quatlib.from_axis_angle(rng.normal(size=(50, 3)), np.pi)
    assert_allclose(np.linalg.norm(quatlib.stereographic(q), axis=1), 1.0)


@given(unit_quaternions())
def test_round_trip(q):
    if q[0] > -0.999:
        assert_allclose(quatlib.from_stereographic(quatlib.stereographic(q)), q, atol=1e-9)


def test_great_circle_becomes_a_circle(rng):
    # A slerp great circle not through the pole projects onto a planar circle: the points
    # are coplanar and equidistant from a centre.
    a, b = random_unit_quaternions(rng, 2)
    points = quatlib.stereographic(quatlib.slerp(a, b, np.linspace(0, 1, 50)))
    centred = points - points.mean(axis=0)
    assert np.linalg.svd(centred, compute_uv=False)[2] < 1e-9          # planar
    # |p - c|^2 = r^2 is linear in (c, r^2 - |c|^2): fit it, then check every point is on it.
    system = np.hstack([2 * points, np.ones((50, 1))])
    solution = np.linalg.lstsq(system, np.sum(points ** 2, axis=1), rcond=None)[0]
    centre = solution[:3]
    radii = np.linalg.norm(points - centre, axis=1)
    assert_allclose(radii, radii[0], rtol=1e-9)


def test_great_circle_through_the_pole_becomes_a_line():
    # Rotations about one axis pass through -1 (360 degrees): their images lie on that axis.
    q = quatlib.from_axis_angle([0, 1, 0], np.linspace(-3, 3, 30))
    points = quatlib.stereographic(q)
    assert_allclose(points[:, [0, 2]], 0.0, atol=1e-15)


def test_the_pole_is_refused():
    with pytest.raises(ValueError, match="pole"):
        quatlib.stereographic([-1, 0, 0, 0])


def test_unnormalised_projection_maps_chords_to_segments(rng):
    a, b = random_unit_quaternions(rng, 2)
    b = b if np.dot(a, b) > 0 else -b
    chord = quatlib.stereographic(quatlib.lerp(a, b, np.linspace(0, 1, 11)), normalize=False)
    ends = quatlib.stereographic(np.array([a, b]))
    direction = (ends[1] - ends[0]) / np.linalg.norm(ends[1] - ends[0])
    offsets = chord - ends[0]
    perpendicular = offsets - np.outer(offsets @ direction, direction)
    assert_allclose(perpendicular, 0.0, atol=1e-12)          # every point on one line
    assert_allclose(chord[[0, -1]], ends, atol=1e-14)


def test_unnormalised_projection_of_unit_points_is_the_same(rng):
    q = random_unit_quaternions(rng, 20)
    q = np.where(q[:, :1] < 0, -q, q)
    assert_allclose(quatlib.stereographic(q, normalize=False), quatlib.stereographic(q))
