"""Checks for the exercises of lesson 09 (animating orientations)."""

import numpy as np

import quatlib

from ..feedback import Hint, shape_of, check_choice, diagnose, function_check, name_the_mistake, number, \
    numbers, value_check


def _speed_judge(speed):
    given = number(speed, "`speed_q1`")
    if abs(given - 60 / 1.5) < 1e-6:
        return
    hints = [(60, "60 degrees is the angle between the keys, not the speed: how long does slerp "
                  "take to turn it?"),
             (90, "a speed is an angle per time, not an angle times a time"),
             (20, "60 degrees is already the 3D angle between the orientations: no halving"),
             (80, "60 degrees is already the 3D angle between the orientations: no doubling"),
             (30, "the keys are 1.5 s apart"),
             (np.radians(60) / 1.5, "that is in radians per second; give degrees per second"),
             (0.025, "that is seconds per degree: the speed is the angle divided by the time")]
    name_the_mistake(given, hints, atol=1e-3)
    raise Hint(f"{given:g} is not it: slerp turns at a constant angular speed from one key to "
               f"the next (lesson 09)")


q1 = value_check("speed_q1", _speed_judge)


def _curves_judge(choice):
    check_choice(choice, "answer_q2", "a", {
        "b": "nlerp's points are lerp's points pushed out onto the sphere: where on the sphere do "
             "they land? (lesson 09)",
        "c": "they do differ in something: look at lesson 09's speed plot",
        "d": "squad's curve bends towards its controls; nlerp stays on the arc between the keys",
    })


q2 = value_check("answer_q2", _curves_judge)


def _speed_inputs(seed):
    rng = np.random.default_rng(seed)
    keys = quatlib.align_signs(quatlib.normalize(rng.normal(size=(4, 4))))
    times = np.sort(rng.uniform(0, 3, 60))
    times = (times - times[0]) / (times[-1] - times[0]) * 3
    path = quatlib.interpolate(keys, times, "squad")
    still = [q for q in quatlib.normalize(rng.normal(size=(200, 4))) if q @ q > 1]
    path[20:24] = still[0] if still else path[20]      # a pause: equal samples, p . p rounds above 1
    path = path * rng.choice([-1.0, 1.0], size=(len(path), 1))      # signs that flip
    return [(path, times)]


def _speed_judge_path(answers):
    ((path, times), result), = list(answers)
    n = len(times)
    what = "`angular_speed(path, times)` on a path sampled at uneven times (signs flipping)"
    if shape_of(result) in ((n - 1,), (n,)):
        raise Hint(f"{what} gave {shape_of(result)[0]} speeds; there is one per interior sample "
                   f"i = 1 .. n - 2, so n - 2 = {n - 2}")
    nan = ("the path pauses for a few samples, where p . q is 1 up to rounding and can come out "
           "a hair above 1, outside np.arccos's [-1, 1]: clip it first")
    given = numbers(result, (n - 2,), what, nan_hint=nan)
    dots = np.clip(np.einsum("ij,ij->i", path[2:], path[:-2]), -1, 1)
    angles = 2 * np.arccos(np.abs(dots))
    span = times[2:] - times[:-2]
    expected = angles / span
    with np.errstate(all="ignore"):
        mistakes = [(2 * np.arccos(dots) / span, "the samples' signs flip along this path: q and "
                                                 "-q are the same orientation, so use |p . q| (or "
                                                 "quatlib.angle_between)"),
                    (angles / 2 / span, "the 3D angle is 2 arccos|p . q| (quatlib.angle_between "
                                        "gives it): no factor 1/2"),
                    (np.arccos(np.abs(dots)) / span, "arccos|p . q| is the 4D angle: the 3D angle "
                                                     "is twice it"),
                    (angles / (times[1:-1] - times[:-2]), "samples i - 1 and i + 1 are "
                                                          "t[i+1] - t[i-1] apart"),
                    (angles / (times[2:] - times[1:-1]), "samples i - 1 and i + 1 are "
                                                         "t[i+1] - t[i-1] apart"),
                    (angles / (2 * (times[1] - times[0])), "the times are uneven: divide by "
                                                           "t[i+1] - t[i-1] at each sample"),
                    (np.degrees(expected), "give the speed in radians per second")]
    forward = np.clip(np.einsum("ij,ij->i", path[2:], path[1:-1]), -1, 1)
    mistakes.append((2 * np.arccos(np.abs(forward)) / span,
                     "the angle is between samples i - 1 and i + 1, the two neighbours"))
    mistakes.append((2 * np.arccos(np.abs(forward)) / (times[2:] - times[1:-1]),
                     "that is the speed between samples i and i + 1; the question asks for the "
                     "angle between samples i - 1 and i + 1 over the time between them"))
    diagnose(given, expected, mistakes, "a squad path sampled at uneven times, with sign flips",
             atol=1e-9)


q3 = function_check("angular_speed", _speed_inputs, _speed_judge_path)
