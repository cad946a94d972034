"""Checks for the exercises of lesson 13 (dual quaternions)."""

import numpy as np

import quatlib
from quatlib import dual

from ..feedback import Hint, check_choice, diagnose, function_check, number, numbers, shown, \
    value_check, random_unit_quaternions


def _point_inputs(seed):
    rng = np.random.default_rng(seed)
    q = random_unit_quaternions(seed + 1300, 6)
    q[0] = -q[0] if q[0, 0] > 0 else q[0]          # one real part with w < 0
    t = rng.normal(scale=2.0, size=(6, 3))
    p = rng.normal(size=(6, 3))
    return [(dual.from_rotation_translation(qi, ti), pi) for qi, ti, pi in zip(q, t, p)]


def _point_judge(answers):
    for (dq, p), result in answers:
        what = f"`move_point(dq, p)` for dq = {shown(dq, 3)}, p = {shown(p, 3)}"
        given = numbers(result, (3,), what)
        r, d = dq[:4], dq[4:]
        t = 2 * quatlib.multiply(d, quatlib.conjugate(r))[1:]
        rp = quatlib.rotate(r, p)
        mistakes = [
            (rp, "the translation is missing: R p + t, with t recovered from the dual part"),
            (p + t, "the rotation is missing: the point is turned by the real part r first"),
            (rp + t / 2, "the dual part is t r / 2, so t = 2 d r*: the factor 2 is missing"),
            (rp + 2 * quatlib.multiply(quatlib.conjugate(r), d)[1:],
             "t = 2 d r*, in that order: 2 r* d is the translation turned back by r⁻¹ "
             "(the product does not commute)"),
            (rp + quatlib.multiply(quatlib.conjugate(r), d)[1:],
             "t = 2 d r*, in that order and with the factor 2"),
            (rp - t, "t = 2 d r*, not 2 r d* (which is -t: the conjugate of a pure quaternion "
                     "is its negative)"),
            (rp + 2 * d[1:], "d is t r / 2, not t / 2: multiply by r* to remove the rotation, "
                             "t = 2 d r*"),
            (quatlib.rotate(quatlib.conjugate(r), p) + t,
             "that turns p by r⁻¹ (r* p r): the rotation is r p r*"),
            (quatlib.rotate(r, p + t), "the translation comes after the rotation: R p + t, "
                                       "not R (p + t)"),
            (rp + quatlib.rotate(r, t), "t is already in world coordinates: R p + t, not "
                                        "R p + R t"),
        ]
        diagnose(given, rp + t, mistakes, f"dq = {shown(dq, 3)}, p = {shown(p, 3)}")


q1 = function_check("move_point", _point_inputs, _point_judge, forbid=("quatlib.dual",))


def _area_judge(area):
    given = number(area, "`area_q2`")
    w, theta = 0.25, np.radians(120)
    right = 1 - 2 * w * (1 - w) * (1 - np.cos(theta))
    mistakes = [
        (np.sqrt(right), "that is the factor by which the ring's radius shrinks, "
                         "|(1 - w) + w e^(iθ)|; its area shrinks by the square"),
        (1 - 2 * w * (1 - w) * (1 + np.cos(theta)),
         "check the sign of cos θ (with no twist, θ = 0, the area must stay 1), and check that "
         "θ is the whole twist of 120 degrees, not half of it"),
        (1 - w * (1 - w) * (1 - np.cos(theta)), "expand |(1 - w) + w e^(iθ)|² again: the cross "
                                                "term is 2 w (1 - w) cos θ"),
        (1.0, "that is what DQS gives; the question asks about linear blend skinning"),
        (0.0, "the ring collapses to a point only for w = 1/2 and a twist of 180 degrees"),
        (100 * right, "give a fraction of the rest area (between 0 and 1), not a percent"),
        (1 - 2 * w * (1 - w) * (1 - np.cos(120.0)), "np.cos takes radians: 120 went in "
                                                    "as radians"),
        (((1 - w) + w * np.cos(theta)) ** 2, "the factor (1 - w) + w e^(iθ) is complex: its "
                                             "imaginary part w sin θ counts too"),
    ]
    diagnose(given, right, mistakes, "LBS, a ring with weight w = 0.25 on the twisted bone, "
             "twist 120 degrees", atol=2e-3, reveal=False)


q2 = value_check("area_q2", _area_judge)


def _choice_judge(choice):
    check_choice(choice, "answer_q3", "b", {
        "a": "slerp + lerp moves the chosen reference point on a straight line, so another "
             "choice of the gripper's origin gives another motion (the lesson compares the "
             "centre and the nose)",
        "c": "a weighted sum of two rotation matrices is not a rotation: in between, the "
             "gripper would shrink and shear (what linear blend skinning does to a twisted arm)",
        "d": "without normalising, the sum's real part is shorter than 1 in between and the "
             "eight numbers are not a rigid motion",
    })


q3 = value_check("answer_q3", _choice_judge)
