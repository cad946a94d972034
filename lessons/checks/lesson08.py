"""Checks for the exercises of lesson 08 (squad)."""

import numpy as np

import quatlib

from ..feedback import check_choice, close_rotation, diagnose, function_check, numbers, \
    value_check


def _keys(seed, spread=0.8, n=5):
    rng = np.random.default_rng(seed)
    start = quatlib.normalize(rng.normal(size=4))
    start = start if start[0] < 0 else -start          # w < 0: flipping to w >= 0 changes things
    steps = quatlib.from_rotation_vector(spread * rng.normal(size=(n - 1, 3)))
    keys = [start]
    for step in steps:
        keys.append(quatlib.multiply(step, keys[-1]))
    return quatlib.align_signs(np.array(keys))


def _control_inputs(seed):
    keys = _keys(seed)
    return [(keys[i - 1], keys[i], keys[i + 1]) for i in (1, 2, 3)]


def _control_judge(answers):
    for index, ((q_prev, q, q_next), result) in enumerate(answers, start=1):
        context = f"interior key {index}"
        given = numbers(result, (4,), f"`squad_control(q_prev, q, q_next)` for {context}")
        inv = quatlib.inverse(q)
        to_prev = quatlib.log(quatlib.multiply(inv, q_prev))
        to_next = quatlib.log(quatlib.multiply(inv, q_next))
        expected = quatlib.squad_controls(np.array([q_prev, q, q_next]))[1]
        right_side = quatlib.log(quatlib.multiply(q_prev, inv)) + quatlib.log(quatlib.multiply(q_next, inv))
        mistakes = [
            (-expected, "that is -a_i: the same rotation, but the formula's sign matters here "
                        "(squad slerps between controls without flipping): return q_i exp(...)"),
            (quatlib.multiply(q, quatlib.exp((to_prev + to_next) / 4)),
             "the exponent has a minus sign: a_i = q_i exp(-(log(q_i⁻¹ q_i-1) + log(q_i⁻¹ q_i+1)) / 4)"),
            (quatlib.multiply(q, quatlib.exp(-(to_prev + to_next) / 2)),
             "divide the sum of the two logarithms by 4, not 2"),
            (quatlib.multiply(q, quatlib.exp(-(to_prev + to_next))),
             "divide the sum of the two logarithms by 4"),
            (quatlib.multiply(quatlib.exp(-(to_prev + to_next) / 4), q),
             "exp(...) goes on the right of q_i: a_i = q_i exp(...), not exp(...) q_i"),
            (quatlib.exp(-(to_prev + to_next) / 4), "a_i = q_i exp(...): multiply the exponential "
                                                    "by q_i on the left"),
            (quatlib.multiply(q, quatlib.exp(-right_side / 4)),
             "q_i⁻¹ goes on the left inside the logarithms: log(q_i⁻¹ q_i-1), not log(q_i-1 q_i⁻¹)"),
            (quatlib.multiply(q, quatlib.exp(-(to_prev - to_next) / 4)),
             "the two logarithms are added, not subtracted"),
            (quatlib.multiply(q, -(to_prev + to_next) / 4), "the exponent must go through exp: "
                                                           "a_i = q_i exp(...)"),
            (quatlib.multiply(q, quatlib.multiply(quatlib.exp(-to_prev / 4), quatlib.exp(-to_next / 4))),
             "exp(A + B) is not exp(A) exp(B) for quaternions that do not commute: add the two "
             "logarithms first, then take one exp"),
            (quatlib.multiply(q, quatlib.multiply(quatlib.exp(-to_next / 4), quatlib.exp(-to_prev / 4))),
             "exp(A + B) is not exp(B) exp(A) for quaternions that do not commute: add the two "
             "logarithms first, then take one exp"),
            (quatlib.multiply(q, quatlib.exp(-(quatlib.log(q_prev) + quatlib.log(q_next)) / 4)),
             "the logarithms are of the relative rotations q_i⁻¹ q_i-1 and q_i⁻¹ q_i+1, not of "
             "the keys themselves"),
        ]
        diagnose(given, expected, mistakes, context)


q1 = function_check("squad_control", _control_inputs, _control_judge,
                    forbid=("quatlib.squad_controls", "quatlib.splines"))


def _nlerp(a, b, t):
    q = (1 - t) * a + t * b
    return q / np.linalg.norm(q)


def _squad_inputs(seed):
    keys = _keys(seed + 10, spread=1.6, n=6)
    controls = quatlib.squad_controls(keys)
    segments = [(keys[k], keys[k + 1], controls[k], controls[k + 1]) for k in range(len(keys) - 1)]
    segments += [tuple(-x for x in segments[1])]      # the same segment with every sign flipped
    cases = [(*segment, t) for segment in segments for t in (0.2, 0.5, 0.8)]
    for k in range(60):           # a point where the two inner slerps' w have opposite signs
        more = _keys(seed * 100 + k + 50, spread=1.6, n=4)
        more_controls = quatlib.squad_controls(more)
        found = [(more[i], more[i + 1], more_controls[i], more_controls[i + 1], t)
                 for i in range(3) for t in (0.3, 0.5, 0.7)
                 if quatlib.slerp(more[i], more[i + 1], t, shortest=False)[0]
                 * quatlib.slerp(more_controls[i], more_controls[i + 1], t, shortest=False)[0] < 0]
        if found:
            cases.append(found[0])
            break
    return cases


def _squad_judge(answers):
    for (q0, q1_, a0, a1, t), result in answers:
        context = f"t = {t}, q0 . q1 = {q0 @ q1_:+.3f}, a0 . a1 = {a0 @ a1:+.3f}"
        given = numbers(result, (4,), f"`fixed_squad(q0, q1, a0, a1, {t})` for {context}")
        expected = quatlib.squad(q0, q1_, a0, a1, t)
        s = quatlib.slerp

        def variant(short_keys, short_controls, short_outer, weight=2 * t * (1 - t)):
            return s(s(q0, q1_, t, shortest=short_keys), s(a0, a1, t, shortest=short_controls),
                     weight, shortest=short_outer)

        all_three = "the sign flips come from shortest=True: use shortest=False in all three slerps"
        mistakes = [
            (variant(True, True, True), "the inner slerps flip signs when a dot product is "
                                        "negative: use shortest=False in all three slerps"),
            (variant(True, True, False), all_three + " (the inner ones still flip)"),
            (variant(False, True, False), all_three + " (the controls' slerp still flips)"),
            (variant(True, False, False), all_three + " (the keys' slerp still flips)"),
            (variant(False, False, True), all_three + " (the outer slerp still flips)"),
            (variant(False, True, True), all_three),
            (variant(True, False, True), all_three),
            (variant(False, False, False, t), "the outer weight is 2t(1 - t), as in the snippet"),
            (s(quatlib.canonical(s(q0, q1_, t, shortest=False)),
               quatlib.canonical(s(a0, a1, t, shortest=False)), 2 * t * (1 - t), shortest=False),
             "turning the inner results to w >= 0 (canonical) flips signs too: keep the signs "
             "the slerps give"),
            (variant(False, False, False, t * (1 - t)), "the outer weight is 2t(1 - t), as in the "
                                                         "snippet"),
            (_nlerp(s(q0, q1_, t, shortest=False), s(a0, a1, t, shortest=False), 2 * t * (1 - t)),
             "squad blends with slerp at every level; a normalised lerp (nlerp) moves at another "
             "pace"),
            (_nlerp(_nlerp(q0, q1_, t), _nlerp(a0, a1, t), 2 * t * (1 - t)),
             "squad blends with slerp at every level; nlerp moves at another pace"),
        ]
        diagnose(given, expected, mistakes, context, atol=1e-9,
                 same=lambda a, b: close_rotation(a, b, 1e-9))


q2 = function_check("fixed_squad", _squad_inputs, _squad_judge,
                    forbid=("quatlib.squad", "quatlib.interpolate"))


def _smoothness_judge(choice):
    check_choice(choice, "answer_q3", "b", {
        "a": "that describes piecewise slerp; what do squad's controls change at the keys? "
             "(lesson 08)",
        "c": "look again at lesson 08's measurement of squad's angular acceleration at the keys",
        "d": "squad passes through every key: the weight 2t(1 - t) is 0 at both ends of a segment",
    })


q3 = value_check("answer_q3", _smoothness_judge)
