"""Checks for the exercises of lesson 00 (start here)."""

import numpy as np

import quatlib

from ..feedback import Hint, shape_of, check_choice, close, diagnose, function_check, numbers, shown, \
    value_check


def _axis_angle_inputs(seed):
    rng = np.random.default_rng(seed)
    axes = rng.normal(size=(6, 3)) * rng.uniform(0.3, 3, size=(6, 1))
    degrees = np.concatenate([rng.uniform(-170, 170, 3), [rng.uniform(200, 340), 180.0, 0.0]])
    return list(zip(axes, degrees))


def _axis_angle_judge(answers):
    for (axis, degrees), result in answers:
        what = f"`axis_angle_quaternion({shown(axis)}, {degrees:.4g})`"
        given = numbers(result, (4,), what)
        unit = axis / np.linalg.norm(axis)
        half = np.radians(degrees) / 2
        expected = np.concatenate([[np.cos(half)], unit * np.sin(half)])
        mistakes = [
            (np.concatenate([[np.cos(2 * half)], unit * np.sin(2 * half)]),
             "the angle inside q is half the rotation angle: cos(θ/2) and sin(θ/2), not cos θ "
             "(lesson 00, 'A quaternion from an axis and an angle')"),
            (np.concatenate([[np.cos(degrees / 2)], unit * np.sin(degrees / 2)]),
             "degrees went into np.cos and np.sin, which expect radians: convert with np.radians"),
            (np.concatenate([[np.cos(degrees)], unit * np.sin(degrees)]),
             "degrees went into np.cos and np.sin (which expect radians), and the angle must be "
             "halved: cos(θ/2), a sin(θ/2)"),
            (np.concatenate([[np.cos(half)], axis * np.sin(half)]),
             "the axis must be a unit vector: divide it by its length first (np.linalg.norm)"),
            (np.concatenate([[np.cos(half)], axis / (axis @ axis) * np.sin(half)]),
             "divide the axis by its length |a| (np.linalg.norm), not by |a|²"),
            (np.concatenate([[np.cos(np.radians(degrees // 2))], unit * np.sin(np.radians(degrees // 2))]),
             "degrees // 2 is integer (floor) division: halve with / 2"),
            (np.concatenate([[abs(np.cos(half))], unit * np.sin(half) * np.sign(np.cos(half))]),
             "that is the quaternion with w >= 0, -q here: the same rotation, but the formula's "
             "quaternion has w = cos(θ/2), which is negative for turns beyond 180 degrees"),
            (np.concatenate([unit * np.sin(half), [np.cos(half)]]),
             "quatlib's order is scalar first: [w, x, y, z], with w = cos(θ/2) first"),
            (np.concatenate([[np.sin(half)], unit * np.cos(half)]),
             "cos goes with the scalar part and sin with the vector part: <cos(θ/2), a sin(θ/2)>"),
            (np.concatenate([[np.cos(half)], -unit * np.sin(half)]),
             "that is the rotation by -θ (the conjugate): the vector part is +a sin(θ/2)"),
            (-expected, "that is -q: the same rotation, but the formula's quaternion has "
                        "w = cos(θ/2); return the formula's sign"),
        ]
        if not close(given, expected, 1e-9) and np.isclose(degrees, 0):
            raise Hint(f"{what}: a turn by 0 degrees is the identity, and the formula gives "
                       f"w = cos 0 = 1 for it; got {shown(given)}")
        diagnose(given, expected, mistakes, f"axis {shown(axis, 3)}, {degrees:.1f} degrees")


q1 = function_check("axis_angle_quaternion", _axis_angle_inputs, _axis_angle_judge,
                    forbid=("quatlib",))


def _turned_judge(turned):
    if shape_of(turned) == (4,):
        raise Hint("`turned` is a vector: give its 3 numbers (x, y, z), not a quaternion")
    given = numbers(turned, (3,), "`turned`")
    mistakes = [([0, -1, 0], "that is a turn by -90 degrees: with the axis pointing at you, a "
                             "positive angle turns counter-clockwise (right-hand rule, lesson 00's "
                             "conventions table)"),
                ([1, 0, 0], "a quarter turn about z does move the x axis: only vectors along z "
                            "stay put"),
                ([-1, 0, 0], "that is a half turn (180 degrees), not a quarter turn"),
                ([0, 0, 1], "a turn about z keeps the z component: (1, 0, 0) stays in the xy-plane"),
                ([0, 0, -1], "a turn about z keeps the z component: (1, 0, 0) stays in the xy-plane"),
                ([np.sqrt(0.5), np.sqrt(0.5), 0], "that is a turn by 45 degrees: the vector turns "
                                                  "by the whole angle; only the quaternion holds "
                                                  "the half angle"),
                ([np.cos(90), np.sin(90), 0], "that is a turn by 90 radians: the question's 90 is "
                                              "in degrees")]
    diagnose(given, quatlib.rotate(quatlib.from_axis_angle([0, 0, 1], np.pi / 2), [1, 0, 0]),
             mistakes, "+90 degrees about z applied to (1, 0, 0)", atol=1e-3, reveal=False)


q2 = value_check("turned", _turned_judge)


def _full_turn_judge(choice):
    check_choice(choice, "answer_q3", "b", {
        "a": "[1, 0, 0, 0] is the identity, which is the same rotation as a full turn; but the "
             "question asks what the formula gives: evaluate cos(θ/2) and sin(θ/2) at θ = 360 "
             "degrees (lesson 05 explains why two quaternions give one rotation)",
        "c": "w = cos(θ/2) = 0 would need θ = 180 degrees: that is a half turn about z",
        "d": "the formula always gives a unit quaternion (cos² + sin² = 1); [0, 0, 0, 0] is not one",
    })


q3 = value_check("answer_q3", _full_turn_judge)
