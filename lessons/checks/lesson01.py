"""Checks for the exercises of lesson 01 (rotations, Euler's theorem, gimbal lock)."""

import numpy as np

import quatlib

from ..feedback import Hint, shape_of, check_choice, diagnose, function_check, number, \
    random_unit_quaternions, value_check


def _angle_inputs(seed):
    rng = np.random.default_rng(seed + 100)
    axis = rng.normal(size=3)
    qs = [quatlib.from_axis_angle(axis, np.radians(rng.uniform(95, 115)))]  # no mistake clips here
    qs += list(random_unit_quaternions(seed, 5)) + [quatlib.from_axis_angle(axis, 1e-4)]
    matrices = [quatlib.to_matrix(q) for q in qs]
    for angle in (np.pi, 0.0):          # a half turn and the identity, rounded past [-1, 1]
        axes = rng.normal(size=(200, 3))
        candidates = quatlib.to_matrix(quatlib.from_axis_angle(axes, angle))
        outside = [m for m in candidates if abs((np.trace(m) - 1) / 2) > 1]
        matrices.append(outside[0] if outside else candidates[0])
    return [(m,) for m in matrices]


def _angle_judge(answers):
    for (R,), result in answers:
        trace = np.trace(R)
        expected = np.arccos(np.clip((trace - 1) / 2, -1, 1))
        context = f"a rotation by {np.degrees(expected):.4g} degrees"
        if shape_of(result) == (3, 3):
            raise Hint(f"`rotation_angle(R)` must give one number, the angle, not a matrix ({context})")
        nan = ("np.arccos is defined on [-1, 1] only, and near 0 and 180 degrees rounding can put "
               "(tr R - 1) / 2 just outside: clip it first (np.clip)") \
            if abs((trace - 1) / 2) > 1 - 1e-9 else None
        given = number(result, f"`rotation_angle(R)` for {context}", nan_hint=nan)
        with np.errstate(all="ignore"):
            mistakes = [
                (np.degrees(expected), "that is in degrees; the exercise asks for radians"),
                (np.arccos(np.clip(trace / 2, -1, 1)), "tr R = 1 + 2 cos θ: subtract 1 before "
                                                        "dividing by 2"),
                (np.arccos(np.clip(trace - 1, -1, 1)), "tr R = 1 + 2 cos θ: divide tr R - 1 by 2"),
                (np.arccos(np.clip(trace - 0.5, -1, 1)), "operator precedence: trace - 1 / 2 is "
                                                          "trace - 0.5; write (trace - 1) / 2"),
                (expected / 2, "that is half the angle (the angle inside the quaternion); the "
                               "trace gives the whole rotation angle"),
                (2 * expected, "that is twice the angle: tr R = 1 + 2 cos θ gives θ itself"),
                (np.arccos(np.clip((R.sum() - 1) / 2, -1, 1)), "the trace is the sum of the "
                                                                "diagonal only (np.trace), not of "
                                                                "all nine entries"),
                ((trace - 1) / 2, "that is cos θ: take np.arccos of it"),
                (np.arccos(np.clip((trace + 1) / 2, -1, 1)), "tr R = 1 + 2 cos θ: subtract 1 from "
                                                              "the trace, do not add it"),
            ]
        mistakes = [(wrong, message) for wrong, message in mistakes
                    if not np.isclose(wrong, 0) and not np.isclose(wrong, np.pi)]   # clipped: no clue
        diagnose(given, expected, mistakes, context, atol=1e-7)


q1 = function_check("rotation_angle", _angle_inputs, _angle_judge, forbid=("quatlib",))


def _roll_judge(roll):
    given = number(roll, "`roll_q2`")
    target = quatlib.from_euler("ZYX", np.radians([30, 90, 0]))
    mine = quatlib.from_euler("ZYX", np.radians([0, 90, given]))
    if quatlib.angle_between(mine, target) < 1e-6:
        return
    wrapped = (given + 180) % 360 - 180
    if np.isclose(wrapped, 30):
        raise Hint("at pitch +90 yaw and roll turn about the same axis, so only one combination "
                   "of the two matters (lesson 01, 'Euler angles and gimbal lock'): work out "
                   "which, sign included")
    if abs(given) < 2 * np.pi and not np.isclose(given, 0) and \
            quatlib.angle_between(quatlib.from_euler("ZYX", np.radians([0, 90, np.degrees(given)])),
                                  target) < 1e-6:
        raise Hint("that looks like radians: give the roll in degrees")
    if np.isclose(wrapped, 0):
        raise Hint("with yaw 0 and roll 0 the 30 degrees of yaw are lost: at pitch +90 yaw and "
                   "roll turn about the same axis, so the roll must make up for the yaw")
    raise Hint(f"roll {given:g} gives another orientation: at pitch +90 only yaw - roll matters "
               f"(lesson 01, 'Euler angles and gimbal lock')")


q2 = value_check("roll_q2", _roll_judge)


def _lock_judge(choice):
    check_choice(choice, "answer_q3", "c", {
        "a": "at pitch 0 the three turning axes are perpendicular: the best case, not a lock",
        "b": "at pitch 45 the yaw and roll axes are 45 degrees apart; the volume the three axes "
             "span is cos(45°) = 0.71, not 0",
        "d": "every three-angle description has a lock somewhere (lesson 01: the volume spanned "
             "by the three turning axes reaches 0)",
    })


q3 = value_check("answer_q3", _lock_judge)
