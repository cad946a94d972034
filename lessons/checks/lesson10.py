"""Checks for the exercises of lesson 10 (rotation splines)."""

import numpy as np

import quatlib

from ..feedback import check_choice, diagnose, function_check, numbers, shown, value_check


def _controls(seed):
    rng = np.random.default_rng(seed)
    c = [quatlib.normalize(rng.normal(size=4))]
    for step in quatlib.from_rotation_vector(0.9 * rng.normal(size=(3, 3))):
        c.append(quatlib.multiply(step, c[-1]))
    c = np.array(c)
    c[2] = -c[2]                                             # a control given with the other sign
    return c


def _bezier_inputs(seed):
    c = _controls(seed)
    return [(*c, t) for t in (0.0, 0.2, 0.5, 0.85, 1.0)]


def _bezier_judge(answers):
    for (c0, c1, c2, c3, t), result in answers:
        c = np.array([c0, c1, c2, c3])
        given = numbers(result, (4,), f"`cubic_bezier(c0, c1, c2, c3, {t})`")
        expected = quatlib.splines.bezier(c, t)

        def casteljau(step):
            first = [step(c[i], c[i + 1]) for i in range(3)]
            second = [step(first[0], first[1]), step(first[1], first[2])]
            return step(second[0], second[1])

        def nl(a, b):
            q = (1 - t) * a + t * b
            return q / np.linalg.norm(q)

        lerped = c[0] * (1 - t) ** 3 + 3 * c[1] * (1 - t) ** 2 * t + 3 * c[2] * (1 - t) * t ** 2 + c[3] * t ** 3
        mistakes = [
            (casteljau(lambda a, b: quatlib.slerp(a, b, t)),
             "De Casteljau uses the controls as given: slerp(..., shortest=False) in all six "
             "slerps (one control here comes with the other sign)"),
            (lerped, "that is the Euclidean Bezier curve (lerps): it leaves the sphere; use slerp "
                     "at each level"),
            (lerped / np.linalg.norm(lerped), "that is the Euclidean Bezier curve pushed onto the "
                                              "sphere, not De Casteljau with slerp"),
            (casteljau(nl), "that is De Casteljau with nlerp; use slerp at each level"),
            (quatlib.splines.bezier(c, 1 - t), "the curve runs backwards: slerp(a, b, t) starts "
                                               "at a, so at t = 0 the result must be c0"),
            (quatlib.slerp(c0, c3, t, shortest=False), "that is one slerp from c0 to c3: De "
                                                       "Casteljau uses all four controls"),
            (quatlib.slerp(quatlib.slerp(c0, c1, t, shortest=False),
                           quatlib.slerp(c1, c2, t, shortest=False), t, shortest=False),
             "De Casteljau on four controls has three levels: 3 slerps, then 2, then 1"),
            (quatlib.slerp(quatlib.slerp(c0, c1, t, shortest=False),
                           quatlib.slerp(c2, c3, t, shortest=False), t, shortest=False),
             "each level slerps neighbours: c0-c1, c1-c2, c2-c3, then the neighbours of those, "
             "three levels in all"),
        ]
        diagnose(given, expected, mistakes, f"t = {t}")


q1 = function_check("cubic_bezier", _bezier_inputs, _bezier_judge,
                    forbid=("quatlib.splines",))


def _tangent_inputs(seed):
    rng = np.random.default_rng(seed)
    return [(*rng.normal(size=(2, 3)), *rng.uniform(0.3, 3, 2)) for _ in range(5)]


def _tangent_judge(answers):
    for (r_before, r_after, d_before, d_after), result in answers:
        context = f"durations {d_before:.2f} s and {d_after:.2f} s"
        given = numbers(result, (3,), f"`tangent(r_before, r_after, {d_before:.3g}, {d_after:.3g})`")
        total = d_before + d_after
        expected = (d_after * r_before + d_before * r_after) / total
        mistakes = [((r_before + r_after) / 2, "the plain average is right only for equal "
                                               "durations: weight each rate by the *other* "
                                               "segment's duration"),
                    ((d_before * r_before + d_after * r_after) / total,
                     "that is the mean rate over both segments, (p+ - p-)/(t+ - t-), a tangent "
                     "some texts use; lesson 10's tangent (the parabola's) weights each rate by "
                     "the *other* segment's duration"),
                    (d_after * r_before + d_before * r_after, "divide the weighted sum by the "
                                                              "total duration d_before + d_after"),
                    ((r_before / d_before + r_after / d_after) / 2, "the chord rates are already "
                                                                    "per second: do not divide "
                                                                    "them by the durations"),
                    ((r_after - r_before) / total, "the tangent blends the two rates; it is not "
                                                   "their difference"),
                    (r_before + r_after, "the two rates are blended (a weighted average), not added"),
                    ((d_after * r_before + d_before * r_after) / 2, "divide the weighted sum by the "
                                                                    "total duration d_before + "
                                                                    "d_after, not by 2"),
                    ((d_before * r_before + d_after * r_after) / 2, "the chord rates are already "
                                                                    "per second: blend them "
                                                                    "directly, weighted by the "
                                                                    "other segment's duration"),
                    ((d_after * r_before - d_before * r_after) / total, "the two weighted rates "
                                                                        "are added, not subtracted"),
                    (r_after, "the tangent blends both rates, the one before the key and the "
                              "one after it"),
                    (r_before, "the tangent blends both rates, the one before the key and the "
                               "one after it")]
        diagnose(given, expected, mistakes, context)


q2 = function_check("tangent", _tangent_inputs, _tangent_judge)


def _c2_judge(choice):
    check_choice(choice, "answer_q3", "d", {
        "a": "piecewise slerp's angular velocity already jumps at every key",
        "b": "squad's angular acceleration jumps at the keys (lesson 08 measured it)",
        "c": "lesson 10 measured Catmull-Rom's angular acceleration at the keys: it jumps",
    })


q3 = value_check("answer_q3", _c2_judge)
