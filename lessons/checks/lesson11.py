"""Checks for the exercises of lesson 11 (orientations in practice)."""

import numpy as np

import quatlib

from ..feedback import Hint, shape_of, close, close_rotation, diagnose, function_check, name_the_mistake, \
    number, numbers, random_unit_quaternions, shown, value_check


def _view_inputs(seed):
    return [(q,) for q in random_unit_quaternions(seed, 5)]


def _view_judge(answers):
    for (q,), result in answers:
        context = f"q = {shown(q, 3)}"
        if shape_of(result) == (4, 4):
            raise Hint(f"`view_rotation(q)` must give the 3x3 rotation part, not the 4x4 view "
                       f"matrix ({context})")
        given = numbers(result, (3, 3), f"`view_rotation(q)` for {context}")
        m = quatlib.to_matrix(q)
        mistakes = [(m, "that is the camera's orientation itself; the view matrix undoes it: "
                        "the inverse of a rotation matrix"),
                    (-m.T, "the inverse of a rotation matrix has no minus sign"),
                    (-m, "the inverse of a rotation matrix is not its negative"),
                    (np.diag([1, 1, -1]) @ m.T, "no axis flip is needed: the view rotation is the "
                                                "inverse of the camera's rotation, nothing more"),
                    (m.T @ np.diag([1, 1, -1]), "no axis flip is needed: the view rotation is the "
                                                "inverse of the camera's rotation, nothing more")]
        with np.errstate(all="ignore"):
            mistakes.append((1 / m, "1 / M component by component is not the inverse matrix"))
        diagnose(given, m.T, mistakes, context)


q1 = function_check("view_rotation", _view_inputs, _view_judge)


def _average_inputs(seed):
    rng = np.random.default_rng(seed)
    centre = quatlib.normalize(rng.normal(size=4))
    cases = []
    for _ in range(3):
        qs = quatlib.multiply(quatlib.from_rotation_vector(0.3 * rng.normal(size=(12, 3))), centre)
        signed = qs * rng.choice([-1.0, 1.0], size=(12, 1))
        signed[0] = qs[0]
        signed[1] = -qs[1]                                  # at least one of each sign
        cases.append((signed,))
    plain_sets, unsorted = cases[:3], []
    for k in range(40):                      # spread-out sets whose np.linalg.eig is not sorted
        spread = random_unit_quaternions(seed * 1000 + k, 5) * rng.choice([-1.0, 1.0], size=(5, 1))
        values = np.linalg.eig(spread.T @ spread)[0]
        if np.argmax(values.real) != 0 and np.ptp(values.real) > 0.5 and \
                np.sort(values.real)[-1] - np.sort(values.real)[-2] > 0.3:
            unsorted.append((spread,))
    return plain_sets + unsorted[:2]


def _average_judge(answers):
    for (qs,), result in answers:
        what = "`average(qs)` for 12 quaternions with mixed signs"
        given = numbers(result, (4,), what)
        expected = quatlib.mean(qs)
        if close_rotation(given, expected, 1e-8):
            continue
        values, vectors = np.linalg.eigh(qs.T @ qs)
        unsorted = np.linalg.eig(qs.T @ qs)[1].real
        mistakes = [
            (unsorted[:, 0], "np.linalg.eig does not sort its eigenvalues: take the column of the "
                             "largest (np.argmax), or use np.linalg.eigh, which sorts them"),
            (unsorted[:, -1], "np.linalg.eig does not sort its eigenvalues, so its last column "
                              "need not be the largest's: use np.argmax, or np.linalg.eigh"),
            (quatlib.normalize(qs.mean(axis=0)), "the component average fails when some "
                                                 "quaternions come as -q: use the eigenvector of "
                                                 "the largest eigenvalue of M = Σ q qᵀ"),
            (vectors[-1], "that is a row of the eigenvector matrix: np.linalg.eigh returns the "
                          "eigenvectors as its columns, vectors[:, k]"),
            (vectors[:, 0], "that is the eigenvector of the smallest eigenvalue: np.linalg.eigh "
                            "sorts them in increasing order"),
            (vectors[0], "that is a row of the eigenvector matrix: np.linalg.eigh returns the "
                         "eigenvectors as its columns, vectors[:, k]"),
            (values, "those are the eigenvalues; the average is the eigenvector of the largest"),
            (values[::-1], "those are the eigenvalues; the average is the eigenvector of the largest"),
        ]
        for wrong, message in mistakes:
            if close_rotation(given, wrong, 1e-8):
                raise Hint(message)
        if not np.isclose(np.linalg.norm(given), 1, atol=1e-8):
            if close_rotation(given / np.linalg.norm(given), expected, 1e-8):
                raise Hint(f"your result is not unit (|q| = {np.linalg.norm(given):.4g}): the "
                           f"eigenvector is unit; return it as it is")
            raise Hint(f"your result is not unit (|q| = {np.linalg.norm(given):.4g})")
        if quatlib.angle_between(given, expected) < 0.05:
            raise Hint("close, but not Markley's average: a component average after aligning "
                       "signs is only an approximation; take the eigenvector of the largest "
                       "eigenvalue of M = Σ q qᵀ")
        raise Hint("not the average orientation: build M = Σ q_i q_iᵀ (4x4, qs.T @ qs) and take "
                   "the eigenvector of its largest eigenvalue (np.linalg.eigh)")


q2 = function_check("average", _average_inputs, _average_judge,
                    forbid=("quatlib.mean", "quatlib.averaging"))


def _arcball_judge(angle):
    given = number(angle, "`angle_q3`")
    if abs(given - 120) < 1e-6:
        return
    hints = [(60, "the object does not turn by the angle between the points: reread how the "
                  "arcball's quaternion is built and what rotation angle a quaternion holds"),
             (-120, "give the size of the turn, a positive angle"),
             (30, "the arcball turns the object by more than the angle between the points, not "
                  "less"),
             (240, "that is more than 180 degrees; the turn of q = <v0 . v1, v0 x v1> is at most "
                   "180 for points less than 90 degrees apart"),
             (np.radians(120), "give the angle in degrees"),
             (np.radians(60), "give the angle in degrees, and recall w = cos(θ/2)"),
             (180, "that is a half turn; the turn depends on how far apart the points are")]
    name_the_mistake(given, hints, atol=1e-3)
    raise Hint(f"{given:g} is not it: reread lesson 11's arcball, how its turn relates to the "
               f"angle between the two points")


q3 = value_check("angle_q3", _arcball_judge)
