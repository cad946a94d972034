"""Checks for the exercises of lesson 04 (quaternions and matrices)."""

import numpy as np

import quatlib

from ..feedback import Hint, check_choice, close_rotation, diagnose, function_check, numbers, \
    random_unit_quaternions, shown, value_check

from ..plain import Raised


def _to_matrix_inputs(seed):
    return [(q,) for q in random_unit_quaternions(seed, 6)]


def _halved_off_diagonal(q):
    w, x, y, z = q
    return np.array([[1 - (y * y + z * z), x * y - w * z, x * z + w * y],
                     [x * y + w * z, 1 - (x * x + z * z), y * z - w * x],
                     [x * z - w * y, y * z + w * x, 1 - (x * x + y * y)]])


def _off_diagonal_halved(q):
    m = quatlib.to_matrix(q)
    return np.diag(np.diag(m)) + (m - np.diag(np.diag(m))) / 2


def _to_matrix_judge(answers):
    for (q,), result in answers:
        context = f"q = {shown(q, 3)}"
        given = numbers(result, (3, 3), f"`quaternion_to_matrix(q)` for {context}")
        expected = quatlib.to_matrix(q)
        mistakes = [
            (expected.T, "this is the transpose (the row-vector matrix, the one printed on the "
                         "slides): it turns column vectors the other way; swap the signs of the "
                         "w terms off the diagonal"),
            (_halved_off_diagonal(q), "every entry has a factor 2: 1 - 2(y² + z²), 2(xy - wz), ..."),
            (expected - np.eye(3), "the diagonal entries are 1 - 2(y² + z²), ...: the 1 is missing"),
            (_off_diagonal_halved(q), "the off-diagonal entries have a factor 2 too: 2(xy - wz), "
                                      "2(xz + wy), ..."),
            (quatlib.to_matrix(np.roll(q, 1)), "q is [w, x, y, z], scalar first: w = q[0]"),
            (expected - np.diag(np.diag(expected)) + np.diag(2 - np.diag(expected)),
             "the diagonal entries are 1 - 2(y² + z²), ...: a minus, not a plus"),
        ]
        if not np.allclose(given @ given.T, np.eye(3), atol=1e-6):
            for wrong, message in mistakes:
                if np.allclose(given, wrong, atol=1e-9):
                    raise Hint(f"{message} ({context})")
            raise Hint(f"your matrix is not a rotation (M Mᵀ is not I) for {context}: check the "
                       f"factors 2 and the signs of the entries (lesson 04, 'Quaternion to matrix')")
        if np.allclose(given @ given.T, np.eye(3), atol=1e-9) and np.isclose(np.linalg.det(given), -1):
            raise Hint(f"your matrix has determinant -1: a reflection, not a rotation; a sign of "
                       f"one entry is off ({context})")
        diagnose(given, expected, mistakes, context)


q1 = function_check("quaternion_to_matrix", _to_matrix_inputs, _to_matrix_judge,
                    forbid=("quatlib.to_matrix", "quatlib.rotate"))


def _from_matrix_inputs(seed):
    rng = np.random.default_rng(seed)
    axes = rng.normal(size=(8, 3))
    angles = np.concatenate([rng.uniform(0.1, 3.0, 4), np.pi - np.array([1e-9, 0, 1e-5, 0])])
    half_turn_axes = np.concatenate([np.eye(3), np.eye(3) + 0.2 * rng.normal(size=(3, 3))])
    axes = np.concatenate([axes, half_turn_axes, rng.normal(size=(2, 3))])   # x, y, z largest
    angles = np.concatenate([angles, [np.pi] * 3, [np.pi - 1e-7] * 3, [0.0, 1e-6]])   # and w
    return [(quatlib.to_matrix(quatlib.from_axis_angle(a, t)),) for a, t in zip(axes, angles)]


def _from_matrix_judge(answers):
    failed_far, failed_near = [], []
    for index, ((M,), result) in enumerate(answers):
        q = quatlib.from_matrix(M)
        angle = quatlib.to_axis_angle(q)[1]
        context = f"a rotation by {np.degrees(angle):.7g} degrees"
        near = angle > np.pi - 0.6
        if isinstance(result, Raised) and result.type_name in ("ZeroDivisionError",
                                                               "FloatingPointError"):
            raise Hint(f"{result.type_name} for {context}: near 180 degrees w is about 0; compute "
                       f"the largest of w, x, y, z first, and divide by 4 times that one")
        given = numbers(result, (4,), f"`matrix_to_quaternion(M)` for {context}",
                        nan_hint="the trace formula divides by 4w, which is 0 at 180 degrees; "
                                 "pick the largest of w, x, y, z first")
        if not np.isclose(np.linalg.norm(given), 1, atol=1e-6):
            if close_rotation(given / np.linalg.norm(given), q, 1e-6):
                raise Hint(f"your result is not unit (|q| = {np.linalg.norm(given):.6g}) for "
                           f"{context}: the largest component is sqrt(its diagonal combination) / 2")
            raise Hint(f"your result is not unit (|q| = {np.linalg.norm(given):.6g}) for {context}")
        if close_rotation(given, q, 1e-6):
            continue
        if close_rotation(given, quatlib.conjugate(q), 1e-6):
            raise Hint(f"you found the inverse rotation for {context}: with column vectors, "
                       f"m21 - m12 = 4wx (not m12 - m21)")
        (failed_near if near else failed_far).append(context)
    if failed_near and not failed_far:
        raise Hint(f"right away from 180 degrees, but not for {failed_near[0]}: there w is "
                   f"nearly 0, so neither dividing by it nor taking signs from the differences "
                   f"m21 - m12, ... works; when x, y or z is the largest component, compute it "
                   f"first and the others from the sums m01 + m10 = 4xy, ...")
    if failed_far:
        raise Hint(f"not the rotation of M for {failed_far[0]}: the largest component comes from "
                   f"its diagonal combination (for w: 1 + m00 + m11 + m22 = 4w²), the others from "
                   f"the off-diagonal differences and sums divided by 4 times it (lesson 04)")


q2 = function_check("matrix_to_quaternion", _from_matrix_inputs, _from_matrix_judge,
                    forbid=("quatlib.from_matrix", "quatlib.from_matrix_naive"))


def _slides_judge(choice):
    check_choice(choice, "answer_q3", "b", {
        "a": "the slides' matrix is the transpose of M(q): what does transposing do to a "
             "rotation matrix? (lesson 04, 'A mismatch on the slides')",
        "c": "transposing does not change how far a matrix turns, only which way",
        "d": "the transpose of a rotation matrix is orthonormal with determinant 1: a rotation",
    })


q3 = value_check("answer_q3", _slides_judge)
