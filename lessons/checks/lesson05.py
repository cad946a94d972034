"""Checks for the exercises of lesson 05 (the dot product and the double cover)."""

import numpy as np

import quatlib

from ..feedback import Hint, check_choice, diagnose, function_check, name_the_mistake, number, \
    random_unit_quaternions, value_check


def _between_inputs(seed):
    qs = random_unit_quaternions(seed, 12)
    pairs = list(zip(qs[::2], qs[1::2]))
    negative = [(p, q) for p, q in pairs if p @ q < 0]
    if not negative:                                  # make sure one pair has p . q < 0
        pairs[0] = (pairs[0][0], -pairs[0][1])
    candidates = random_unit_quaternions(seed + 100, 200)
    above = [q for q in candidates if q @ q > 1] or [candidates[0]]
    pairs += [(above[0], above[0].copy()), (above[0], -above[0])]   # same orientation, both signs
    return pairs


def _between_judge(answers):
    for (p, q), result in answers:
        d = float(p @ q)
        context = f"p . q = {d:+.4f}"
        nan = ("p . q can come out a hair above 1 in size through rounding (here p and q are "
               "the same orientation): clip it to [-1, 1] before np.arccos") if abs(abs(d) - 1) < 1e-9 else None
        given = number(result, f"`rotation_angle_between(p, q)` for {context}", nan_hint=nan)
        c = np.clip(d, -1, 1)
        expected = 2 * np.arccos(abs(c))
        mistakes = [
            (2 * np.arccos(c), "q and -q are the same orientation: use |p . q| (without it the "
                               "angle exceeds 180 degrees when p . q < 0: the long way round)"),
            (np.arccos(abs(c)), "that is the 4D angle between p and q, half the 3D rotation angle"),
            (np.arccos(c), "that is the 4D angle between p and q (half the 3D angle), and without "
                           "|p . q| it takes the long way when p . q < 0"),
            (np.degrees(expected), "that is in degrees; the exercise asks for radians"),
            (np.degrees(2 * np.arccos(c)), "that is in degrees (radians are asked for), and "
                                           "without |p . q| it is the long way round"),
            (4 * np.arccos(abs(c)), "2 arccos|p . q| is already the 3D angle: no second doubling"),
            (abs(c), "that is |p . q| itself, a cosine: the angle comes from np.arccos"),
            (np.pi - expected, "no π - ... correction is needed: q and -q are the same rotation, "
                               "so 2 arccos|p . q| is the angle for either sign"),
        ]
        diagnose(given, expected, mistakes, context, atol=1e-7)


q1 = function_check("rotation_angle_between", _between_inputs, _between_judge,
                    forbid=("quatlib.angle_between",))


def _predict_judge(angle):
    given = number(angle, "`angle_q2`")
    d = -0.8
    right = np.degrees(2 * np.arccos(abs(d)))
    if abs(given - right) < 0.1:
        return
    hints = [
        (np.degrees(2 * np.arccos(d)), "that is the long way round: q and -q are the same "
                                       "orientation, so the angle uses |p . q| (lesson 05)"),
        (np.degrees(np.arccos(d)), "that is the 4D angle between p and q, arccos(p . q): the 3D "
                                   "rotation angle is not the 4D angle, and the sign of p . q "
                                   "does not matter (q and -q)"),
        (np.degrees(np.arccos(abs(d))), "that is the 4D angle arccos|p . q|; the 3D rotation "
                                        "angle is related to it by the half-angle rule (lesson 05)"),
        (2 * np.arccos(abs(d)), "that looks like radians: give degrees"),
        (2 * np.arccos(d), "that looks like radians, and it is the long way round"),
        (180 - right, "q and -q are the same orientation: the angle uses |p . q|, and "
                      "2 arccos of it; no 180 - ... is needed"),
        (180 + np.degrees(np.arccos(abs(d))), "that is more than 180 degrees: the shortest turn "
                                              "between two orientations is at most 180"),
    ]
    name_the_mistake(given, hints, atol=0.1)
    if abs(given - right) < 1:
        raise Hint(f"{given:g} is close, but not within 0.1 degree: compute it more exactly")
    if given > 180:
        raise Hint(f"{given:g} degrees is more than 180: the shortest turn between two "
                   f"orientations is at most 180 degrees")
    raise Hint(f"{given:g} is not it: reread how the 3D angle between two orientations follows "
               f"from p . q (lesson 05, 'The half-angle claim')")


q2 = value_check("angle_q2", _predict_judge)


def _canonical_judge(choice):
    check_choice(choice, "answer_q3", "c", {
        "a": "w >= 0 fixes only the first component of each quaternion: try two unit "
             "quaternions with w > 0 whose vector parts point opposite ways, and compute p . q",
        "b": "a strictly positive w fixes only the first component too: try two unit "
             "quaternions with w > 0 whose vector parts point opposite ways, and compute p . q",
        "d": "p . q = 1 only when p = q; different orientations have different dot products",
    })


q3 = value_check("answer_q3", _canonical_judge)
