"""Checks for the exercises of lesson 03 (rotating vectors, composition)."""

import numpy as np

import quatlib

from ..feedback import Hint, shape_of, close, close_rotation, diagnose, function_check, number, numbers, \
    random_unit_quaternions, shown, value_check
from ..plain import Raised


def _pure(v):
    return np.concatenate([[0.0], v])


def _rotate_inputs(seed):
    rng = np.random.default_rng(seed)
    return list(zip(random_unit_quaternions(seed, 6), rng.normal(size=(6, 3))))


def _rotate_judge(answers):
    for (q, v), result in answers:
        context = f"q = {shown(q, 3)}, v = {shown(v, 3)}"
        what = f"`rotate_vector(q, v)` for {context}"
        if shape_of(result) == (4,):
            raise Hint(f"{what} gave 4 numbers: the sandwich gives a pure quaternion <0, v'>; "
                       f"return its vector part (the last three)")
        given = numbers(result, (3,), what)
        conj = quatlib.conjugate(q)
        mistakes = [
            (quatlib.rotate(conj, v), "that is q⁻¹ v q, the inverse rotation: the sandwich is "
                                      "q v q⁻¹ (q on the left)"),
            (quatlib.multiply(q, _pure(v))[1:], "one factor is not enough: q v is not even a "
                                                "pure quaternion; multiply by q⁻¹ on the right as well"),
            (quatlib.multiply(_pure(v), conj)[1:], "both factors are needed: q on the left and "
                                                   "q⁻¹ on the right"),
            (quatlib.multiply(quatlib.multiply(q, _pure(v)), q)[1:],
             "the right factor is q⁻¹ (= the conjugate of q, for a unit q), not q"),
            (quatlib.multiply(quatlib.multiply(q, np.append(v, 0.0)), conj)[1:],
             "the pure quaternion of v is <0, v> = [0, vx, vy, vz]: scalar first"),
            (quatlib.multiply(quatlib.multiply(q, np.append(v, 0.0)), conj)[:3],
             "the pure quaternion of v is [0, vx, vy, vz] (scalar first), and the result's "
             "vector is its last three components"),
            (quatlib.multiply(quatlib.multiply(q, _pure(v)), conj)[:3],
             "the result's vector is the last three components [1:], not the first three"),
            (quatlib.rotate(quatlib.multiply(q, q), v), "that rotates twice: the sandwich uses "
                                                        "q once on each side"),
            ((q * _pure(v) * conj)[1:], "`*` and np.multiply multiply component by component; the "
                                        "quaternion product is quatlib.multiply"),
        ]
        diagnose(given, quatlib.rotate(q, v), mistakes, context)


q1 = function_check("rotate_vector", _rotate_inputs, _rotate_judge,
                    forbid=("quatlib.rotate", "quatlib.to_matrix"))


def _roll_then_yaw_judge(value):
    given = numbers(value, (4,), "`roll_then_yaw`")
    roll = quatlib.from_axis_angle([1, 0, 0], np.pi / 2)
    yaw = quatlib.from_axis_angle([0, 0, 1], np.pi / 2)
    if close_rotation(given, quatlib.multiply(yaw, roll), 1e-9):
        return
    if close(given, yaw * roll, 1e-6) or close(given, roll * yaw, 1e-6):
        raise Hint("`*` multiplies numpy arrays component by component; the product of "
                   "quaternions is quatlib.multiply")
    if close(given, yaw + roll, 1e-6) or close(given, quatlib.normalize(yaw + roll), 1e-6):
        raise Hint("composing rotations multiplies their quaternions; adding them does not")
    if not np.isclose(np.linalg.norm(given), 1, atol=1e-6):
        raise Hint(f"`roll_then_yaw` is not a unit quaternion (|q| = {np.linalg.norm(given):.4g}): "
                   f"the product of two unit quaternions is unit; keep both factors as given")
    roll_rad, yaw_rad = (quatlib.from_axis_angle([1, 0, 0], 90), quatlib.from_axis_angle([0, 0, 1], 90))
    hints = [
        (quatlib.multiply(roll, yaw), "that is still multiply(roll, yaw), the broken snippet: "
                                      "multiply(p, q) applies q first (lesson 03, 'Composition'); "
                                      "which factor is done first here?"),
        (roll, "that is the roll alone: the rotation must do both turns"),
        (yaw, "that is the yaw alone: the rotation must do both turns"),
        (quatlib.multiply(yaw_rad, roll_rad), "from_axis_angle takes radians: keep np.radians(90)"),
        (quatlib.multiply(roll_rad, yaw_rad), "from_axis_angle takes radians: keep np.radians(90)"),
        (quatlib.multiply(quatlib.conjugate(yaw), roll), "no inverse is needed: both turns are "
                                                         "by +90 degrees"),
        (quatlib.multiply(yaw, quatlib.conjugate(roll)), "no inverse is needed: both turns are "
                                                         "by +90 degrees"),
        (quatlib.multiply(roll, quatlib.conjugate(yaw)), "no inverse is needed: both turns are "
                                                         "by +90 degrees"),
        (yaw + roll, "composing rotations multiplies their quaternions; adding them does not"),
        (quatlib.conjugate(quatlib.multiply(yaw, roll)), "that is the inverse of the rotation "
                                                         "asked for: it undoes the two turns"),
        (quatlib.multiply(quatlib.multiply(yaw, roll), quatlib.conjugate(yaw)),
         "that is the roll conjugated by the yaw (a roll about another axis), not the two turns "
         "one after the other: composition is a plain product of the two quaternions"),
    ]
    for wrong, message in hints:
        if close_rotation(given, wrong, 1e-6) or close_rotation(given, quatlib.normalize(wrong), 1e-6):
            raise Hint(message)
    raise Hint("not the rotation 'roll 90 about x, then yaw 90 about z': work out by hand where "
               "the two turns send (1, 0, 0) and (0, 1, 0), then compare with quatlib.rotate of "
               "your quaternion")


q2 = value_check("roll_then_yaw", _roll_then_yaw_judge)


def _axis_angle_inputs(seed):
    qs = random_unit_quaternions(seed, 8)
    qs[0] = qs[0] if qs[0][0] < 0 else -qs[0]                 # at least one with w < 0
    qs[1] = qs[1] if qs[1][0] > 0 else -qs[1]                 # and one with w > 0
    near_half_turn = quatlib.from_axis_angle(qs[2][1:], np.pi - 0.01)
    return [(q,) for q in qs] + [(near_half_turn,), (-near_half_turn,)]


def _axis_angle_judge(answers):
    for (q,), result in answers:
        context = f"q = {shown(q, 3)}"
        what = f"`axis_and_angle(q)` for {context}"
        if isinstance(result, Raised) or result is None:
            numbers(result, (3,), what)                       # says what was raised, or "return"
        if isinstance(result, np.ndarray) and result.shape == (4,) or (
                isinstance(result, (list, tuple)) and len(result) == 4):
            raise Hint(f"{what} gave 4 numbers; return two things, the axis and the angle: "
                       f"return axis, angle")
        if not isinstance(result, (list, tuple)) or len(result) != 2:
            if result is None or result is Ellipsis:
                numbers(result, (3,), what)                   # "forgot return" and the like
            raise Hint(f"{what} must return two things, (axis, angle); got "
                       f"{type(result).__name__ if not isinstance(result, np.ndarray) else 'an array'}")
        first, second = result
        if np.size(first) == 1 and np.size(second) == 3:
            raise Hint(f"{what} gave (angle, axis): return the axis first, then the angle")
        axis = numbers(first, (3,), f"the axis of {what}")
        angle = number(second, f"the angle of {what}")
        true_axis, true_angle = quatlib.to_axis_angle(q)
        if not np.isclose(angle, true_angle, atol=1e-9):
            if np.isclose(angle, 2 * np.pi - true_angle, atol=1e-7):
                raise Hint(f"the angle must be in [0, π]: q and -q are the same rotation; use the "
                           f"one with w >= 0 ({context})")
            if np.isclose(angle, true_angle / 2, atol=1e-7) or np.isclose(angle, np.pi - true_angle / 2, atol=1e-7):
                raise Hint(f"w = cos(θ/2): the rotation angle is twice the angle whose cosine is "
                           f"w ({context})")
            if np.isclose(angle, np.degrees(true_angle), atol=1e-5) or \
                    np.isclose(angle, np.degrees(2 * np.pi - true_angle), atol=1e-5):
                raise Hint(f"the angle must be in radians ({context})")
            raise Hint(f"the angle is not right for {context}: expected {true_angle:.6f}, got "
                       f"{angle:.6f}")
        if close(axis, true_axis, 1e-9):
            continue
        if close(axis, -true_axis, 1e-7):
            raise Hint(f"the axis points the wrong way for {context}: with the angle in [0, π], "
                       f"the axis is v / |v| of the quaternion with w >= 0")
        if close(axis, q[1:], 1e-7) or close(axis, -q[1:], 1e-7):
            raise Hint(f"the axis must be a unit vector: divide v by |v| (= sin(θ/2)) ({context})")
        length = np.linalg.norm(axis)
        if length > 0 and not np.isclose(length, 1) and close(axis / length, true_axis, 1e-7):
            raise Hint(f"the axis points the right way but has length {length:.4g}: divide v by "
                       f"|v| = sin(θ/2) (not by sin θ) so that it is a unit vector ({context})")
        diagnose(axis, true_axis, [], f"the axis for {context}")


q3 = function_check("axis_and_angle", _axis_angle_inputs, _axis_angle_judge,
                    forbid=("quatlib.to_axis_angle", "quatlib.to_rotation_vector"))
