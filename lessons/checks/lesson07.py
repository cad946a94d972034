"""Checks for the exercises of lesson 07 (exp, log, rotation vectors, angular velocity)."""

import numpy as np

import quatlib

from ..feedback import Hint, shape_of, diagnose, function_check, numbers, random_unit_quaternions, shown, \
    value_check


def _exp_inputs(seed):
    rng = np.random.default_rng(seed)
    directions = rng.normal(size=(8, 3))
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    lengths = np.array([rng.uniform(0.3, 2.5), rng.uniform(0.3, 2.5), 0.0, 1e-9, 5e-4, 2e-3,
                        rng.uniform(3.3, 6.0), rng.uniform(6.5, 9.0)])
    return [(d * n,) for d, n in zip(directions, lengths)]


def _exp_judge(answers):
    for (v,), result in answers:
        length = float(np.linalg.norm(v))
        context = f"v = {shown(v, 3)} (|v| = {length:.3g})"
        nan = ("exp(<0, 0>) = 1, and v / |v| divides by 0 there; handle |v| = 0, or use "
               "sin|v| / |v| = np.sinc(|v| / π), which is 1 at 0") if length < 1e-6 else None
        given = numbers(result, (4,), f"`pure_exp(v)` for {context}", nan_hint=nan)
        unit = v / length if length > 0 else v
        expected = quatlib.exp(np.concatenate([[0.0], v]))
        mistakes = [
            (np.concatenate([[np.cos(length / 2)], unit * np.sin(length / 2)]),
             "exp(<0, v>) uses |v| itself: no halving (the half angle is already inside v)"),
            (np.concatenate([[np.sin(length)], unit * np.cos(length)]),
             "cos goes with the scalar part and sin with the vector part"),
            (np.concatenate([[np.cos(length)], v * np.sin(length)]),
             "u is the unit vector v / |v|: the vector part is (v / |v|) sin|v|"),
            (np.concatenate([unit * np.sin(length), [np.cos(length)]]),
             "quatlib's order is scalar first: [cos|v|, u sin|v|]"),
            (np.concatenate([[np.cos(length)], -unit * np.sin(length)]),
             "the vector part is +u sin|v|: that is exp(<0, -v>)"),
        ]
        if length == 0 and np.allclose(given, 0):
            raise Hint("exp(<0, 0>) is the identity quaternion 1 = [1, 0, 0, 0], not 0 "
                       "(cos 0 = 1)")
        if length > np.pi:
            reduced = length % np.pi
            mistakes.append((np.concatenate([[np.cos(reduced)], unit * np.sin(reduced)]),
                             "do not reduce |v|: cos and sin are periodic, and the formula works "
                             "for any length as it is"))
        if expected[0] < 0:
            mistakes.append((-expected, "exp gives one particular quaternion: for |v| > π/2 its "
                                        "w = cos|v| is negative, and flipping it to w >= 0 gives "
                                        "another (-q) than exp's"))
        if length > np.pi:
            mistakes.append((np.concatenate([[-1.0], 0 * v]), "do not clamp |v|: cos and sin "
                                                              "are periodic, the formula works "
                                                              "for any length"))
        if 0 < length < 1e-2:
            mistakes += [(np.array([1.0, 0, 0, 0]),
                          "for short v, exp(<0, v>) is close to <1 - |v|²/2, v>, not exactly the "
                          "identity: keep the formula for small |v| (sin|v| / |v| = "
                          "np.sinc(|v| / π) has no trouble there)"),
                         (np.concatenate([[1.0], v]), "for short v the first-order <1, v> is not "
                                                      "exact (nor unit): keep the formula")]
        diagnose(given, expected, mistakes, context, atol=1e-9)


q1 = function_check("pure_exp", _exp_inputs, _exp_judge,
                    forbid=("quatlib.exp", "quatlib.power", "quatlib.from_rotation_vector"))


def _rotation_vector_inputs(seed):
    qs = random_unit_quaternions(seed, 8)
    qs[0] = qs[0] if qs[0][0] < 0 else -qs[0]                 # at least one with w < 0
    return [(q,) for q in qs]


def _rotation_vector_judge(answers):
    for (q,), result in answers:
        context = f"q = {shown(q, 3)}"
        what = f"`rotation_vector(q)` for {context}"
        if shape_of(result) == (4,):
            raise Hint(f"{what} gave 4 numbers: the rotation vector is the 3-vector part "
                       f"(axis times angle); quatlib.log gives a pure quaternion <0, ...>")
        given = numbers(result, (3,), what)
        expected = quatlib.to_rotation_vector(q)
        raw_log = quatlib.log(q)[1:]
        axis, angle = quatlib.to_axis_angle(q)
        mistakes = [
            (expected / 2, "that is the vector part of log q, half the rotation vector: "
                           "multiply it by 2 (outside the log: log(2q) has the same vector part "
                           "as log q)"),
            (2 * raw_log, "q and -q are the same rotation: take w >= 0 first, or the angle "
                          "exceeds π (the vector comes out longer than π)"),
            (raw_log, "that is log q for the sign as given: double it, and take w >= 0 first"),
            (axis, "that is the unit axis alone: multiply it by the angle"),
            (np.degrees(angle) * axis, "the angle in the rotation vector is in radians"),
            (-expected, "the vector points the wrong way: log q's vector part points along the "
                        "axis of the quaternion with w >= 0"),
            (2 * quatlib.log(quatlib.canonical(q))[:3], "the vector part of [w, x, y, z] is [1:], "
                                                        "not [:3]"),
            (2 * raw_log * 0 + 2 * quatlib.log(q)[:3], "the vector part of [w, x, y, z] is [1:], "
                                                       "not [:3]; and take w >= 0 first"),
        ]
        diagnose(given, expected, mistakes, context)


q2 = function_check("rotation_vector", _rotation_vector_inputs, _rotation_vector_judge,
                    forbid=("quatlib.to_rotation_vector", "quatlib.to_axis_angle"))


def _omega_judge(omega):
    if not isinstance(omega, (list, tuple, np.ndarray)):
        raise Hint("`omega_q3` is a vector: give its 3 numbers (x, y, z), in rad/s")
    given = numbers(omega, (3,), "`omega_q3`")
    times = np.linspace(0, 1, 11)
    path = quatlib.exp(np.outer(times, [0, 0, 0, 1]))
    expected = quatlib.angular_velocity(path, times)[5]
    mistakes = [([0, 0, 1], "the rotation angle of exp(t k) at time t is not t: recall how the "
                            "angle inside a unit quaternion relates to the angle it turns by "
                            "(lesson 07)"),
                ([0, 0, 0.5], "the half-angle rule goes the other way: the rotation angle is "
                              "larger than the exponent's length, not smaller"),
                ([0, 0, -2], "exp(t k) turns about +z by a positive angle: check the sign"),
                ([0, 0, 4], "ω = 2 q' q⁻¹ already includes the factor 2 once"),
                ([0, 0, np.degrees(2)], "give ω in rad/s, not degrees per second"),
                ([2, 0, 0], "k is the z axis: (0, 0, 1)"),
                ([0, 0, 0], "q(t) moves, so ω is not 0"),
                ([0, 0, 2 * np.pi], "2π rad/s would be a full turn every second; how fast does "
                                    "the rotation angle of exp(t k) grow?")]
    diagnose(given, expected, mistakes, "q(t) = exp(t k)", atol=1e-6, reveal=False)


q3 = value_check("omega_q3", _omega_judge)
