"""Checks for the exercises of lesson 06 (lerp, nlerp, slerp)."""

import numpy as np

import quatlib

from ..feedback import Hint, diagnose, function_check, name_the_mistake, number, numbers, \
    random_unit_quaternions, value_check

NOT_FROM_THE_LIBRARY = ("quatlib.slerp", "quatlib.nlerp", "quatlib.interpolate", "quatlib.power")


def _pairs(seed):
    qs = random_unit_quaternions(seed, 10)
    pairs = list(zip(qs[::2], qs[1::2]))
    a = qs[0]
    pairs.append((a, -quatlib.normalize(a + 0.3 * qs[1])))      # a . b < 0
    above = [q for q in random_unit_quaternions(seed + 100, 200) if q @ q > 1]
    equal = above[0] if above else a
    pairs.append((equal, equal.copy()))                          # equal keys: a . a rounds above 1
    pairs.append((a, quatlib.normalize(a + 0.02 * qs[2])))       # close, but not equal
    pairs.append((a, quatlib.slerp(a, qs[3], 0.003 / np.arccos(min(abs(a @ qs[3]), 1)))))  # 0.003 apart
    return pairs


def _slerp_inputs(seed):
    return [(a, b, t) for a, b in _pairs(seed) for t in (0.0, 0.3, 0.75, 1.0)]


def _nlerp(a, b, t):
    q = (1 - t) * a + t * b
    with np.errstate(all="ignore"):            # a mistake's value may be 0 / 0: it matches nothing
        return q / np.linalg.norm(q)


def _slerp_judge(answers):
    for (a, b, t), result in answers:
        d = float(a @ b)
        context = f"a . b = {d:+.3f}, t = {t}"
        equal = np.allclose(a, b)
        nan = ("a equals b here, so θ = 0 and the formula divides 0 by sin 0 = 0 (and rounding "
               "can put a . b a hair above 1, outside np.arccos's [-1, 1]): clip a . b, and when "
               "θ is (nearly) 0 return a (or lerp's weights 1 - t and t)") if equal else None
        given = numbers(result, (4,), f"`my_slerp(a, b, {t})` for {context}", nan_hint=nan)
        expected = quatlib.slerp(a, b, t)
        near = b if d >= 0 else -b
        theta = np.arccos(np.clip(abs(d), -1, 1))
        negated = ("that is minus the right result: you negated a instead of b. Negate b when "
                   "a . b < 0, so that the curve starts at a itself (at t = 0 it must return a)"
                   if d < 0 else "that is minus the right result: the sign matters here; slerp's "
                   "result follows from a and b (do not flip it to w >= 0)")
        mistakes = [
            (a, "that is a itself, but b is not equal to a here: return a only when θ is 0 (or "
                "tiny, below about 1e-9), and use the formula otherwise"),
            (-expected, negated),
            (quatlib.slerp(a, b, t, shortest=False), "a . b < 0: replace b by -b first, or slerp "
                                                     "walks the long way round"),
            (quatlib.slerp(near, a, t), "the weight sin((1 - t)θ) belongs to a and sin(tθ) to b "
                                        "(at t = 0 the result must be a)"),
            (quatlib.lerp(a, near, t), "that is lerp: its result is not unit and its speed is not "
                                       "constant; slerp's weights are the sines"),
            (_nlerp(a, near, t), "that is nlerp: the same arc, but not at constant speed; use "
                                 "the sine weights"),
        ]
        mistakes.append((quatlib.slerp(a, b if a[0] * b[0] >= 0 else -b, t, shortest=False),
                         "the short way depends on the 4D dot product a . b (all four "
                         "components), not on the signs of w alone"))
        if theta > 1e-6:
            mistakes.append(((np.sin((1 - t) * 2 * theta) * a + np.sin(t * 2 * theta) * near)
                             / np.sin(2 * theta), "θ is the 4D angle between a and b, "
                                                  "arccos(a . b), not twice it"))
        diagnose(given, expected, mistakes, context, atol=1e-7)


q1 = function_check("my_slerp", _slerp_inputs, _slerp_judge, forbid=NOT_FROM_THE_LIBRARY)


def _nlerp_inputs(seed):
    return [(a, b, t) for a, b in _pairs(seed)[:-1] for t in (0.25, 0.5, 0.9)]


def _nlerp_judge(answers):
    for (a, b, t), result in answers:
        d = float(a @ b)
        context = f"a . b = {d:+.3f}, t = {t}"
        given = numbers(result, (4,), f"`fixed_nlerp(a, b, {t})` for {context}")
        near = b if d >= 0 else -b
        expected = quatlib.nlerp(a, b, t)
        chord = (1 - t) * a + t * near
        negated = ("that is minus the right result: you negated a instead of b; negate b when "
                   "a . b < 0, so that the result at t = 0 is a itself" if d < 0 else
                   "that is minus the right result: the sign matters here; nlerp's result follows "
                   "from a and b (do not flip it to w >= 0)")
        mistakes = [
            (-expected, negated),
            (chord, "your result is not unit: divide it by its length (np.linalg.norm)"),
            (chord / (chord @ chord), "divide by the length |q|, not by |q|²"),
            (quatlib.nlerp(a, b, t, shortest=False), "a . b < 0: take -b first, or the airplane "
                                                     "turns the long way round"),
            ((1 - t) * a + t * b, "both bugs are still there: take -b when a . b < 0, and "
                                  "normalise the result"),
            (quatlib.slerp(a, b, t), "that is slerp; the snippet is nlerp: fix it, keep the "
                                     "straight blend and normalise it"),
            (_nlerp(a, -near, t), "b is flipped here although a . b >= 0: flip b exactly when "
                                  "the 4D dot product a . b is negative"),
            (_nlerp(near, a, t), "the weights are swapped: (1 - t) goes with a, t with b (at t = 0 "
                                 "the result must be a)"),
        ]
        diagnose(given, expected, mistakes, context)


q2 = function_check("fixed_nlerp", _nlerp_inputs, _nlerp_judge,
                    forbid=NOT_FROM_THE_LIBRARY)


def _length_judge(length):
    given = number(length, "`length_q3`")
    expected = np.cos(np.radians(15))
    if abs(given - expected) < 1e-4:
        return
    hints = [
        (1.0, "lerp's point lies on the chord between a and b, inside the sphere: shorter than 1"),
        (np.cos(np.radians(30)), "not quite: which angle separates a and b in 4D (the half-angle "
                                 "rule), and where is the midpoint of the chord between them?"),
        (np.cos(np.radians(60)), "60 degrees is the 3D angle; a and b are separated in 4D by "
                                 "another angle (the half-angle rule)"),
        (np.cos(np.radians(45)), "a and b are not 90 degrees apart in 4D: use a . b"),
        (np.cos(15), "15 in np.cos is in radians: convert degrees with np.radians"),
        (np.cos(np.radians(7.5)), "one halving too many: which angle separates a and b in 4D, "
                                  "and what is the midpoint's distance for that angle?"),
        (np.cos(30), "np.cos takes radians, and check which angle you need"),
    ]
    name_the_mistake(given, hints, atol=1e-4)
    raise Hint(f"{given:.4f} is not it: reread lesson 06 on lerp's midpoint (how far from the "
               f"centre is the midpoint of the chord between a and b?)")


q3 = value_check("length_q3", _length_judge)
