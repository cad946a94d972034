"""Checks for the exercises of lesson 02 (quaternion algebra)."""

import numpy as np

import quatlib

from ..feedback import Hint, diagnose, function_check, numbers, shown, value_check


def _product_inputs(seed):
    rng = np.random.default_rng(seed)
    return [(p, q) for p, q in rng.normal(size=(6, 2, 4))]


def _product_judge(answers):
    for (p, q), result in answers:
        what = f"`hamilton_product(p, q)` for p = {shown(p, 3)}, q = {shown(q, 3)}"
        given = numbers(result, (4,), what)
        s, v, s2, v2 = p[0], p[1:], q[0], q[1:]
        cross = np.cross(v, v2)
        mistakes = [
            (quatlib.multiply(q, p), "you computed q p: the product does not commute, and the "
                                     "cross product v x v' changes sign when the factors swap "
                                     "(JPL's rule ij = -k gives this too)"),
            (np.concatenate([[s * s2 + v @ v2], s * v2 + s2 * v + cross]),
             "the scalar part is s s' - v . v' (i² = j² = k² = -1 gives the minus sign)"),
            (np.concatenate([[s * s2 + v @ v2], s * v2 + s2 * v - cross]),
             "two signs are off: the scalar part is s s' - v . v' and the vector part has + v x v'"),
            (np.concatenate([[s * s2 - v @ v2], s * v2 + s2 * v]),
             "the vector part needs the cross product too: s v' + s' v + v x v'"),
            (np.concatenate([[s * s2 - v @ v2], cross]),
             "the vector part has three terms: s v' + s' v + v x v'"),
            (np.concatenate([[s * s2 - v @ v2], s * v2 + cross]),
             "the vector part has three terms: s v' + s' v + v x v' (one is missing)"),
            (np.concatenate([[s * s2 - v @ v2], s2 * v + cross]),
             "the vector part has three terms: s v' + s' v + v x v' (one is missing)"),
            (np.concatenate([[-v @ v2], s * v2 + s2 * v + cross]),
             "the scalar part is s s' - v . v': the product of the scalars is missing"),
            (p * q, "multiplying component by component is not the quaternion product"),
            (np.concatenate([[s * s2 - v @ v2], s * v + s2 * v2 + cross]),
             "in the vector part each scalar multiplies the *other* vector: s v' + s' v"),
            (np.roll(quatlib.multiply(p, q), -1), "the result must be scalar first: [w, x, y, z]"),
            (quatlib.conjugate(quatlib.multiply(p, q)), "that is the conjugate of p q: check the "
                                                        "signs of the vector part"),
            (np.concatenate([[p[0] * q[0] - p[:3] @ q[:3]], p[0] * q[:3] + q[0] * p[:3]
                             + np.cross(p[:3], q[:3])]),
             "the vector part of [w, x, y, z] is p[1:], after the scalar p[0] (not p[:3])"),
        ]
        diagnose(given, quatlib.multiply(p, q), mistakes, f"p = {shown(p, 3)}, q = {shown(q, 3)}")


q1 = function_check("hamilton_product", _product_inputs, _product_judge,
                    forbid=("quatlib.multiply", "quatlib.Quaternion"))


def _inverse_inputs(seed):
    rng = np.random.default_rng(seed)
    return [(q,) for q in rng.normal(size=(6, 4)) * rng.uniform(0.3, 3, size=(6, 1))]


def _inverse_judge(answers):
    for (q,), result in answers:
        what = f"`quaternion_inverse(q)` for q = {shown(q, 3)} (|q| = {np.linalg.norm(q):.3g})"
        given = numbers(result, (4,), what)
        conjugate = q * np.array([1, -1, -1, -1])
        n2 = q @ q
        mistakes = [
            (conjugate, "the conjugate is the inverse only of a unit quaternion; in general "
                        "divide it by |q|²"),
            (conjugate / np.sqrt(n2), "divide the conjugate by |q|² (q . q), not by |q|"),
            (conjugate / n2 ** 2, "divide the conjugate by |q|² once, not by |q|⁴"),
            (q / n2, "the inverse is the *conjugate* divided by |q|²: negate the vector part"),
            (-q / n2, "negate the vector part only; the scalar part keeps its sign"),
            (-conjugate / n2, "negate the vector part only; the scalar part keeps its sign"),
            (conjugate * n2, "divide the conjugate by |q|², do not multiply by it"),
            (conjugate / (q[1:] @ q[1:]), "|q|² = w² + x² + y² + z² includes the scalar part"),
        ]
        with np.errstate(all="ignore"):
            mistakes.append((1 / q, "1/q component by component is not the inverse: q⁻¹ is the "
                                    "conjugate divided by |q|²"))
        diagnose(given, quatlib.inverse(q), mistakes, f"q = {shown(q, 3)}")


q2 = function_check("quaternion_inverse", _inverse_inputs, _inverse_judge,
                    forbid=("quatlib.inverse",))


def _square_judge(square):
    if not isinstance(square, (list, tuple, np.ndarray)):
        raise Hint("`square_q3` must be 4 numbers [w, x, y, z], even where some are 0")
    given = numbers(square, (4,), "`square_q3`")
    mistakes = [([-2, 0, 0, 2], "ij and ji are not equal: look up both in Hamilton's table"),
                ([-2, 0, 0, -2], "ij = k and ji = -k: the two cross terms ij + ji cancel"),
                ([2, 0, 0, 0], "i² = j² = -1 (Hamilton's table), so the squares add up to a negative"),
                ([2, 0, 0, 2], "i² = j² = -1, and ij + ji cancel (ij = k, ji = -k)"),
                ([0, 0, 0, 2], "the squares i² and j² are not 0: each is -1"),
                ([0, 0, 0, -2], "the squares i² and j² are not 0, and the cross terms ij + ji cancel"),
                ([0, 0, 0, 0], "the cross terms cancel, but the squares do not vanish: look up i² "
                               "and j² in Hamilton's table"),
                ([0, 1, 1, 0], "that is i + j itself; square it: (i + j)(i + j) = i² + ij + ji + j²"),
                ([-1, 0, 0, 0], "both squares count: i² and j² are -1 each"),
                ([1, 0, 0, 0], "i² = j² = -1, and both squares count")]
    diagnose(given, quatlib.multiply([0, 1, 1, 0], [0, 1, 1, 0]), mistakes, "(i + j)(i + j)",
             atol=1e-9, reveal=False)


q3 = value_check("square_q3", _square_judge)
