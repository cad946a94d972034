"""Tests of squad, squad_controls, align_signs and interpolate over key sequences."""

import numpy as np
import pytest
from numpy.testing import assert_allclose
from scipy.spatial.transform import Rotation, Slerp

import quatlib
from conftest import random_unit_quaternions, same_rotation

STEPS_PER_SEGMENT = 1000


@pytest.fixture
def far_keys(rng):
    """Six keys, each 150 degrees (3D) from the last about a random axis: hard for squad."""
    keys = [quatlib.identity()]
    for _ in range(5):
        turn = quatlib.from_axis_angle(rng.normal(size=3), np.radians(150))
        keys.append(quatlib.multiply(turn, keys[-1]))
    return quatlib.align_signs(np.array(keys))


def dense(n_keys):
    return np.linspace(0, n_keys - 1, (n_keys - 1) * STEPS_PER_SEGMENT + 1)


def test_squad_is_the_slides_nested_slerp(rng):
    q0, q1, a0, a1 = quatlib.align_signs(random_unit_quaternions(rng, 4))
    t = np.linspace(0, 1, 11)
    inner = quatlib.slerp(q0, q1, t, shortest=False)
    outer = quatlib.slerp(a0, a1, t, shortest=False)
    expected = quatlib.slerp(inner, outer, 2 * t * (1 - t), shortest=False)
    assert_allclose(quatlib.squad(q0, q1, a0, a1, t), expected, atol=1e-15)


def test_squad_passes_through_its_keys(rng):
    q0, q1, a0, a1 = random_unit_quaternions(rng, 4)
    assert_allclose(quatlib.squad(q0, q1, a0, a1, 0.0), q0, atol=1e-15)
    assert_allclose(quatlib.squad(q0, q1, a0, a1, 1.0), q1, atol=1e-15)


def test_squad_controls_formula(rng):
    keys = quatlib.align_signs(random_unit_quaternions(rng, 5))
    controls = quatlib.squad_controls(keys)
    assert_allclose(controls[0], keys[0]) and assert_allclose(controls[-1], keys[-1])
    for i in range(1, 4):
        qi_inv = quatlib.inverse(keys[i])
        tangent = (quatlib.log(quatlib.multiply(qi_inv, keys[i - 1]))
                   + quatlib.log(quatlib.multiply(qi_inv, keys[i + 1])))
        expected = quatlib.multiply(keys[i], quatlib.exp(-tangent / 4))
        assert_allclose(controls[i], expected, atol=1e-15)
    assert_allclose(quatlib.norm(controls), 1.0)


def test_squad_controls_broadcast_over_leading_axes(rng):
    keys = quatlib.align_signs(random_unit_quaternions(rng, 15).reshape(3, 5, 4))
    controls = quatlib.squad_controls(keys)
    assert controls.shape == (3, 5, 4)
    assert_allclose(controls[1], quatlib.squad_controls(keys[1]))


def test_align_signs_makes_neighbours_agree_without_changing_rotations(rng):
    keys = random_unit_quaternions(rng, 50)
    aligned = quatlib.align_signs(keys)
    assert np.all(quatlib.dot(aligned[1:], aligned[:-1]) >= 0)
    assert same_rotation(aligned, keys)


def test_interpolate_hits_every_key_with_every_method(far_keys):
    s = np.arange(len(far_keys), dtype=float)
    for method in quatlib.interpolation.METHODS:
        assert same_rotation(quatlib.interpolate(far_keys, s, method), far_keys, atol=1e-14)


def test_interpolate_slerp_matches_scipy_slerp(rng):
    keys = random_unit_quaternions(rng, 6)
    s = np.linspace(0, 5, 301)
    expected = Slerp(np.arange(6), Rotation.from_quat(keys, scalar_first=True))(s)
    assert same_rotation(quatlib.interpolate(keys, s, "slerp"),
                         expected.as_quat(scalar_first=True), atol=1e-12)


def test_interpolate_makes_keys_sign_consistent(rng):
    keys = quatlib.align_signs(random_unit_quaternions(rng, 4))
    flipped = keys * np.array([1, -1, 1, -1])[:, None]
    s = np.linspace(0, 3, 61)
    for method in ("nlerp", "slerp", "squad"):
        assert_allclose(quatlib.interpolate(flipped, s, method),
                        quatlib.interpolate(keys, s, method), atol=1e-14)


def test_interpolate_broadcasts_s_shape(rng):
    keys = random_unit_quaternions(rng, 4)
    assert quatlib.interpolate(keys, np.zeros((2, 3)), "squad").shape == (2, 3, 4)
    assert quatlib.interpolate(keys, 1.5).shape == (4,)


def test_far_keys_really_are_hard(far_keys):
    # The controls of consecutive keys point into opposite hemispheres: a squad whose inner
    # slerps flip to the short way jumps inside those segments.
    controls = quatlib.squad_controls(far_keys)
    assert np.any(quatlib.dot(controls[1:], controls[:-1]) < 0)


def flipping_squad(q0, q1, a0, a1, t):
    """The bug: squad built from shortest-path slerps."""
    return quatlib.slerp(quatlib.slerp(q0, q1, t), quatlib.slerp(a0, a1, t), 2 * t * (1 - t))


def test_squad_is_continuous_inside_every_segment(far_keys):
    controls = quatlib.squad_controls(far_keys)
    t = np.linspace(0, 1, STEPS_PER_SEGMENT + 1)
    worst_ours, worst_flipping = 0.0, 0.0
    for i in range(len(far_keys) - 1):
        args = (far_keys[i], far_keys[i + 1], controls[i], controls[i + 1], t)
        ours = quatlib.squad(*args)
        flipping = flipping_squad(*args)
        worst_ours = max(worst_ours, quatlib.angle_between(ours[1:], ours[:-1]).max())
        worst_flipping = max(worst_flipping,
                             quatlib.angle_between(flipping[1:], flipping[:-1]).max())
    # 150 degrees per segment in 1000 steps: a smooth path moves well under 1 degree a step.
    assert np.degrees(worst_ours) < 1.0
    assert np.degrees(worst_flipping) > 10.0


def velocity_jumps_at_keys(keys, method):
    """|w(key + 2h) - w(key - 2h)| at each interior key, for a sampling step h."""
    s = dense(len(keys))
    omega = quatlib.angular_velocity(quatlib.interpolate(keys, s, method), s)
    at_keys = np.arange(1, len(keys) - 1) * STEPS_PER_SEGMENT
    return np.linalg.norm(omega[at_keys + 2] - omega[at_keys - 2], axis=-1), omega


def test_squad_angular_velocity_is_continuous_at_keys(far_keys):
    jumps, omega = velocity_jumps_at_keys(far_keys, "squad")
    speed = np.linalg.norm(omega, axis=-1).max()
    assert np.all(jumps < 0.05 * speed)


def test_piecewise_slerp_angular_velocity_jumps_at_keys(far_keys):
    jumps, omega = velocity_jumps_at_keys(far_keys, "slerp")
    speed = np.linalg.norm(omega, axis=-1).max()
    assert np.all(jumps > 0.3 * speed)


def test_piecewise_slerp_speed_is_constant_within_segments(far_keys):
    s = dense(len(far_keys))
    omega = quatlib.angular_velocity(quatlib.interpolate(far_keys, s, "slerp"), s)
    inside = np.ones(len(s), bool)
    inside[::STEPS_PER_SEGMENT] = False                    # the keys themselves
    assert_allclose(np.linalg.norm(omega[inside], axis=-1), np.radians(150), rtol=1e-9)


def test_squad_with_two_keys_is_slerp(rng):
    keys = quatlib.align_signs(random_unit_quaternions(rng, 2))
    s = np.linspace(0, 1, 21)
    assert_allclose(quatlib.interpolate(keys, s, "squad"),
                    quatlib.interpolate(keys, s, "slerp"), atol=1e-15)


def test_lerp_method_is_not_normalised(rng):
    keys = quatlib.align_signs(random_unit_quaternions(rng, 3))
    out = quatlib.interpolate(keys, [0.5, 1.5], "lerp")
    assert np.all(quatlib.norm(out) < 1)
