"""A catalogue of plausible student answers to the 36 exercise questions.

Written by a fresh-context reviewer from the questions' prompts alone, without reading the checks
or the reference solutions, and verified by the reviewer against independent reference answers:
every "wrong" entry differs from a right answer on some valid input (or calls a function the
prompt forbids), every "right" entry agrees on every input, edge cases included. Five entries
that call a function the final prompts forbid were relabelled "wrong" afterwards.
tests/test_exercise_catalogue.py runs each entry in a live kernel and checks the verdict and
the hint.
"""

CATALOGUE = []


def E(lesson, question, verdict, mistake, source):
    CATALOGUE.append(dict(lesson=lesson, question=question, verdict=verdict,
                          mistake=mistake, source=source.strip("\n") + "\n"))


# ---------------------------------------------------------------- Lesson 00 q1
L, Q = "00", "q1"
E(L, Q, "wrong", "degrees passed to cos/sin without converting to radians", '''
def axis_angle_quaternion(axis, degrees):
    a = np.asarray(axis, float)
    a = a / np.linalg.norm(a)
    return np.concatenate([[np.cos(degrees / 2)], a * np.sin(degrees / 2)])
''')
E(L, Q, "wrong", "full angle instead of half angle", '''
def axis_angle_quaternion(axis, degrees):
    theta = np.radians(degrees)
    a = axis / np.linalg.norm(axis)
    return np.concatenate([[np.cos(theta)], a * np.sin(theta)])
''')
E(L, Q, "wrong", "axis not normalised", '''
def axis_angle_quaternion(axis, degrees):
    theta = np.radians(degrees)
    return np.concatenate([[np.cos(theta / 2)], np.asarray(axis) * np.sin(theta / 2)])
''')
E(L, Q, "wrong", "scalar last [x, y, z, w] (scipy order)", '''
def axis_angle_quaternion(axis, degrees):
    theta = np.radians(degrees)
    a = axis / np.linalg.norm(axis)
    return np.concatenate([a * np.sin(theta / 2), [np.cos(theta / 2)]])
''')
E(L, Q, "wrong", "sin and cos swapped", '''
def axis_angle_quaternion(axis, degrees):
    theta = np.radians(degrees)
    a = axis / np.linalg.norm(axis)
    return np.concatenate([[np.sin(theta / 2)], a * np.cos(theta / 2)])
''')
E(L, Q, "wrong", "flips to w >= 0 (canonical), but the prompt wants the formula's sign", '''
def axis_angle_quaternion(axis, degrees):
    theta = np.radians(degrees)
    a = axis / np.linalg.norm(axis)
    q = np.concatenate([[np.cos(theta / 2)], a * np.sin(theta / 2)])
    if q[0] < 0:
        q = -q
    return q
''')
E(L, Q, "wrong", "calls quatlib.from_axis_angle (numpy only)", '''
def axis_angle_quaternion(axis, degrees):
    return quatlib.from_axis_angle(axis, np.radians(degrees))
''')
E(L, Q, "wrong", "uses quatlib via an alias imported inside the function", '''
def axis_angle_quaternion(axis, degrees):
    import quatlib as ql
    return ql.from_axis_angle(axis, degrees * np.pi / 180)
''')
E(L, Q, "wrong", "forgot return", '''
def axis_angle_quaternion(axis, degrees):
    theta = np.radians(degrees)
    a = axis / np.linalg.norm(axis)
    q = np.concatenate([[np.cos(theta / 2)], a * np.sin(theta / 2)])
''')
E(L, Q, "wrong", "nested list [[w, x, y, z]]", '''
def axis_angle_quaternion(axis, degrees):
    theta = np.radians(degrees)
    a = axis / np.linalg.norm(axis)
    return [[np.cos(theta / 2), *(a * np.sin(theta / 2))]]
''')
E(L, Q, "wrong", "returns (w, vector) pair instead of 4 numbers", '''
def axis_angle_quaternion(axis, degrees):
    theta = np.radians(degrees)
    a = axis / np.linalg.norm(axis)
    return (np.cos(theta / 2), a * np.sin(theta / 2))
''')
E(L, Q, "wrong", "normalises with the squared length", '''
def axis_angle_quaternion(axis, degrees):
    theta = np.radians(degrees)
    a = axis / np.dot(axis, axis)
    return np.concatenate([[np.cos(theta / 2)], a * np.sin(theta / 2)])
''')
E(L, Q, "right", "returns a plain list, deg2rad, math by hand", '''
def axis_angle_quaternion(axis, degrees):
    half = np.deg2rad(degrees) / 2
    n = np.sqrt(axis[0] ** 2 + axis[1] ** 2 + axis[2] ** 2)
    s = np.sin(half) / n
    return [np.cos(half), axis[0] * s, axis[1] * s, axis[2] * s]
''')
E(L, Q, "right", "tuple, pi/360 factor", '''
def axis_angle_quaternion(axis, degrees):
    half = degrees * np.pi / 360
    u = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    return (np.cos(half), *(np.sin(half) * u))
''')
E(L, Q, "right", "np.hstack, docstring mentions quatlib.from_axis_angle", '''
def axis_angle_quaternion(axis, degrees):
    """Like quatlib.from_axis_angle, but in degrees and written with numpy only."""
    theta = np.radians(degrees)
    u = axis / np.linalg.norm(axis)
    return np.hstack([np.cos(theta / 2), np.multiply(u, np.sin(theta / 2))])
''')

# ---------------------------------------------------------------- Lesson 00 q2
L, Q = "00", "q2"
for val, note in [("[0, -1, 0]", "clockwise instead of counterclockwise"),
                  ("[1, 0, 0]", "thinks the rotation leaves x unchanged"),
                  ("[-1, 0, 0]", "180 degrees (double angle)"),
                  ("[0.7071, 0.7071, 0]", "45 degrees (half angle used as the turn)"),
                  ("[0, 0, 1]", "rotated towards the axis"),
                  ("[0, 1]", "only 2 numbers"),
                  ("[0, 0, 1, 0]", "4 numbers: the quaternion part"),
                  ("[np.cos(90), np.sin(90), 0]", "cos/sin of 90 in radians"),
                  ("[[0], [1], [0]]", "3x1 column instead of 3 numbers")]:
    E(L, Q, "wrong", note, f"turned = {val}")
for val, note in [("[0, 1, 0]", "list of ints"), ("(0.0, 1.0, 0.0)", "tuple of floats"),
                  ("np.array([np.cos(np.pi / 2), np.sin(np.pi / 2), 0.0])", "computed, 6e-17 in x"),
                  ("np.array([0., 1., 0.])", "numpy array")]:
    E(L, Q, "right", note, f"turned = {val}")

# ---------------------------------------------------------------- Lesson 00 q3 (b)
def choice(L, Q, name, right, wrongs):
    for val, note in wrongs:
        E(L, Q, "wrong", note, f"{name} = {val}")
    r = right
    for val, note in [(f'"{r}"', "lower case"), (f'"{r.upper()}"', "upper case"),
                      (f'"({r})"', "with parentheses"), (f"'{r})'", "with closing parenthesis")]:
        E(L, Q, "right", note, f"{name} = {val}")


choice("00", "q3", "answer_q3", "b", [
    ('"a"', "360 degrees is the identity, so thinks the quaternion is [1,0,0,0]"),
    ('"A"', "same as (a), upper case"),
    ('"(a)"', "same as (a), parenthesised"),
    ('"c"', "thinks the axis appears with sin = 1"),
    ('"d"', "thinks cos and sin both vanish"),
    ('"ab"', "both a and b since they are the same rotation"),
    ('"a or b"', "hedges"),
    ("1", "index of the option instead of the letter"),
    ("[-1, 0, 0, 0]", "the quaternion instead of the letter"),
])

# ---------------------------------------------------------------- Lesson 01 q1
L, Q = "01", "q1"
E(L, Q, "wrong", "no clip: NaN when rounding pushes (tr-1)/2 past +-1", '''
def rotation_angle(R):
    return np.arccos((np.trace(R) - 1) / 2)
''')
E(L, Q, "wrong", "forgot the -1: arccos(tr/2)", '''
def rotation_angle(R):
    return np.arccos(np.clip(np.trace(R) / 2, -1, 1))
''')
E(L, Q, "wrong", "(tr+1)/2 sign error", '''
def rotation_angle(R):
    return np.arccos(np.clip((np.trace(R) + 1) / 2, -1, 1))
''')
E(L, Q, "wrong", "returns degrees", '''
def rotation_angle(R):
    return np.degrees(np.arccos(np.clip((np.trace(R) - 1) / 2, -1, 1)))
''')
E(L, Q, "wrong", "doubles the angle (half-angle confusion)", '''
def rotation_angle(R):
    return 2 * np.arccos(np.clip((np.trace(R) - 1) / 2, -1, 1))
''')
E(L, Q, "wrong", "off-by-one in the diagonal (R[2,1] instead of R[2,2])", '''
def rotation_angle(R):
    tr = R[0, 0] + R[1, 1] + R[2, 1]
    return np.arccos(np.clip((tr - 1) / 2, -1, 1))
''')
E(L, Q, "wrong", "sums all entries instead of the diagonal", '''
def rotation_angle(R):
    return np.arccos(np.clip((np.sum(R) - 1) / 2, -1, 1))
''')
E(L, Q, "wrong", "uses quatlib (numpy only)", '''
def rotation_angle(R):
    return quatlib.to_axis_angle(quatlib.from_matrix(R))[1]
''')
E(L, Q, "wrong", "forgot return", '''
def rotation_angle(R):
    angle = np.arccos(np.clip((np.trace(R) - 1) / 2, -1, 1))
''')
E(L, Q, "wrong", "integer-rounds the cosine", '''
def rotation_angle(R):
    c = (np.trace(R) - 1) // 2
    return np.arccos(np.clip(c, -1, 1))
''')
E(L, Q, "right", "clip with min/max, sum(np.diag)", '''
def rotation_angle(R):
    c = (sum(np.diag(R)) - 1) / 2
    return float(np.arccos(max(-1.0, min(1.0, c))))
''')
E(L, Q, "right", "arctan2 of the skew part and the trace", '''
def rotation_angle(R):
    s = 0.5 * np.linalg.norm([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    c = (np.trace(R) - 1) / 2
    return np.arctan2(s, c)
''')
E(L, Q, "right", "einsum trace, 0-d array result", '''
def rotation_angle(R):
    return np.arccos(np.clip((np.einsum("ii", R) - 1) / 2, -1.0, 1.0))
''')

# ---------------------------------------------------------------- Lesson 01 q2 (-30)
L, Q = "01", "q2"
for val, note in [("30", "sign error: roll = yaw"), ("0", "thinks roll stays 0"), ("60", "adds yaw twice"),
                  ("90", "confuses with the pitch"), ("np.radians(-30)", "radians instead of degrees"),
                  ("150", "off by 180"), ("-60", "doubles the yaw"), ("210", "30 + 180")]:
    E(L, Q, "wrong", note, f"roll_q2 = {val}")
for val, note in [("-30", "the answer"), ("330", "-30 + 360"), ("-390.0", "-30 - 360"),
                  ("np.float64(-30.0)", "numpy scalar"), ("np.degrees(-np.pi / 6)", "computed")]:
    E(L, Q, "right", note, f"roll_q2 = {val}")

choice("01", "q3", "answer_q3", "c", [
    ('"a"', "thinks level flight (pitch 0) is the singular case"),
    ('"A"', "same, upper case"),
    ('"b"', "thinks 45 degrees"),
    ('"d"', "thinks three angles always suffice"),
    ('"(d)"', "same, parentheses"),
    ('"ac"', "two letters"),
    ("90", "the pitch value instead of the letter"),
])

# ---------------------------------------------------------------- Lesson 02 q1
L, Q = "02", "q1"
E(L, Q, "wrong", "cross product order swapped (gives q p)", '''
def hamilton_product(p, q):
    s, v = p[0], p[1:]
    t, u = q[0], q[1:]
    return np.concatenate([[s * t - np.dot(v, u)], s * u + t * v + np.cross(u, v)])
''')
E(L, Q, "wrong", "+ v.v' in the scalar part", '''
def hamilton_product(p, q):
    s, v = p[0], p[1:]
    t, u = q[0], q[1:]
    return np.concatenate([[s * t + np.dot(v, u)], s * u + t * v + np.cross(v, u)])
''')
E(L, Q, "wrong", "forgot the s' v term", '''
def hamilton_product(p, q):
    s, v = p[0], p[1:]
    t, u = q[0], q[1:]
    return np.concatenate([[s * t - np.dot(v, u)], s * u + np.cross(v, u)])
''')
E(L, Q, "wrong", "elementwise np.multiply", '''
def hamilton_product(p, q):
    return np.multiply(p, q)
''')
E(L, Q, "wrong", "calls quatlib.multiply", '''
def hamilton_product(p, q):
    return quatlib.multiply(p, q)
''')
E(L, Q, "wrong", "forbidden function through a module-level alias", '''
from quatlib import multiply as mul

def hamilton_product(p, q):
    return mul(p, q)
''')
E(L, Q, "wrong", "forbidden function via import inside the function", '''
def hamilton_product(p, q):
    import quatlib as ql
    return ql.multiply(p, q)
''')
E(L, Q, "wrong", "module-level attribute alias", '''
prod = quatlib.multiply

def hamilton_product(p, q):
    return prod(p, q)
''')
E(L, Q, "wrong", "returns (scalar, vector) tuple", '''
def hamilton_product(p, q):
    s, v = p[0], p[1:]
    t, u = q[0], q[1:]
    return s * t - np.dot(v, u), s * u + t * v + np.cross(v, u)
''')
E(L, Q, "wrong", "forgot return", '''
def hamilton_product(p, q):
    s, v = p[0], p[1:]
    t, u = q[0], q[1:]
    result = np.concatenate([[s * t - np.dot(v, u)], s * u + t * v + np.cross(v, u)])
''')
E(L, Q, "wrong", "off-by-one slicing: vector part p[0:3]", '''
def hamilton_product(p, q):
    s, v = p[0], p[0:3]
    t, u = q[0], q[0:3]
    return np.concatenate([[s * t - np.dot(v, u)], s * u + t * v + np.cross(v, u)])
''')
E(L, Q, "right", "scalar/vector form, returned as a list", '''
def hamilton_product(p, q):
    s, v = p[0], p[1:]
    t, u = q[0], q[1:]
    vec = s * u + t * v + np.cross(v, u)
    return [s * t - np.dot(v, u), vec[0], vec[1], vec[2]]
''')
E(L, Q, "right", "left-multiplication matrix from its own derivation", '''
def hamilton_product(p, q):
    w, x, y, z = p
    L = np.array([[w, -x, -y, -z],
                  [x, w, -z, y],
                  [y, z, w, -x],
                  [z, -y, x, w]])
    return L @ q
''')
E(L, Q, "right", "docstring mentions quatlib.multiply; helper whose name contains 'multiply'", '''
def my_multiply(p, q):
    """Same as quatlib.multiply(p, q), written out by hand."""
    s, v = p[0], p[1:]
    t, u = q[0], q[1:]
    return np.r_[s * t - np.dot(v, u), np.multiply(s, u) + np.multiply(t, v) + np.cross(v, u)]

hamilton_product = my_multiply
''')
E(L, Q, "right", "explicit components, tuple", '''
def hamilton_product(p, q):
    a1, b1, c1, d1 = p
    a2, b2, c2, d2 = q
    return (a1*a2 - b1*b2 - c1*c2 - d1*d2,
            a1*b2 + b1*a2 + c1*d2 - d1*c2,
            a1*c2 - b1*d2 + c1*a2 + d1*b2,
            a1*d2 + b1*c2 - c1*b2 + d1*a2)
''')

# ---------------------------------------------------------------- Lesson 02 q2
L, Q = "02", "q2"
E(L, Q, "wrong", "conjugate only (fine for unit q only)", '''
def quaternion_inverse(q):
    return np.array([q[0], -q[1], -q[2], -q[3]])
''')
E(L, Q, "wrong", "divides by |q| instead of |q|^2", '''
def quaternion_inverse(q):
    return quatlib.conjugate(q) / np.linalg.norm(q)
''')
E(L, Q, "wrong", "negates the whole quaternion", '''
def quaternion_inverse(q):
    return -q / np.dot(q, q)
''')
E(L, Q, "wrong", "negates w instead of the vector part", '''
def quaternion_inverse(q):
    return np.array([-q[0], q[1], q[2], q[3]]) / np.dot(q, q)
''')
E(L, Q, "wrong", "elementwise reciprocal", '''
def quaternion_inverse(q):
    return 1 / q
''')
E(L, Q, "wrong", "q / |q|^2 without conjugating", '''
def quaternion_inverse(q):
    return q / np.dot(q, q)
''')
E(L, Q, "wrong", "conjugate divided by |q|^4", '''
def quaternion_inverse(q):
    return quatlib.conjugate(q) / np.dot(q, q) ** 2
''')
E(L, Q, "wrong", "forgot return", '''
def quaternion_inverse(q):
    inv = quatlib.conjugate(q) / np.dot(q, q)
''')
E(L, Q, "wrong", "normalises, then conjugates (unit inverse of the wrong length)", '''
def quaternion_inverse(q):
    return quatlib.conjugate(quatlib.normalize(q))
''')
E(L, Q, "right", "conjugate / dot", '''
def quaternion_inverse(q):
    return quatlib.conjugate(q) / np.dot(q, q)
''')
E(L, Q, "wrong", "calls quatlib.inverse, which the prompt forbids", '''
def quaternion_inverse(q):
    return quatlib.inverse(q)
''')
E(L, Q, "right", "list comprehension with norm squared", '''
def quaternion_inverse(q):
    n2 = np.linalg.norm(q) ** 2
    return [c / n2 for c in (q[0], -q[1], -q[2], -q[3])]
''')
E(L, Q, "right", "sign vector multiply", '''
def quaternion_inverse(q):
    return np.multiply([1, -1, -1, -1], q) / np.sum(q * q)
''')

# ---------------------------------------------------------------- Lesson 02 q3 ([-2,0,0,0])
L, Q = "02", "q3"
for val, note in [("[-2, 0, 0, 2]", "assumes ij = ji = k (commutative)"),
                  ("[2, 0, 0, 0]", "forgot that i^2 = -1"),
                  ("[0, 0, 0, 0]", "thinks everything cancels"),
                  ("[-2, 0, 0, -2]", "ij = ji = -k"),
                  ("[0, 0, 0, 2]", "only the cross terms"),
                  ("[-1, 0, 0, 0]", "thinks (i+j)^2 behaves like a unit quaternion square"),
                  ("[0, 1, 1, 0]", "returns i + j itself"),
                  ("[[-2, 0, 0, 0]]", "nested list"),
                  ("-2", "a number instead of 4 numbers")]:
    E(L, Q, "wrong", note, f"square_q3 = {val}")
for val, note in [("[-2, 0, 0, 0]", "list"), ("(-2.0, 0.0, 0.0, 0.0)", "tuple of floats"),
                  ("np.array([-2.0, 0, 0, 0])", "numpy array"),
                  ("quatlib.multiply([0, 1, 1, 0], [0, 1, 1, 0])", "computed with quatlib")]:
    E(L, Q, "right", note, f"square_q3 = {val}")

# ---------------------------------------------------------------- Lesson 03 q1
L, Q = "03", "q1"
E(L, Q, "wrong", "q^-1 v q (inverse rotation)", '''
def rotate_vector(q, v):
    p = np.concatenate([[0.0], v])
    return quatlib.multiply(quatlib.multiply(quatlib.conjugate(q), p), q)[1:]
''')
E(L, Q, "wrong", "returns the 4-component pure quaternion", '''
def rotate_vector(q, v):
    p = np.concatenate([[0.0], v])
    return quatlib.multiply(quatlib.multiply(q, p), quatlib.conjugate(q))
''')
E(L, Q, "wrong", "only one product q v (no sandwich)", '''
def rotate_vector(q, v):
    p = np.concatenate([[0.0], v])
    return quatlib.multiply(q, p)[1:]
''')
E(L, Q, "wrong", "calls quatlib.rotate", '''
def rotate_vector(q, v):
    return quatlib.rotate(q, v)
''')
E(L, Q, "wrong", "uses quatlib.to_matrix", '''
def rotate_vector(q, v):
    return quatlib.to_matrix(q) @ v
''')
E(L, Q, "wrong", "forbidden function via alias", '''
from quatlib import rotate as turn

def rotate_vector(q, v):
    return turn(q, v)
''')
E(L, Q, "wrong", "v embedded as <v, 0> (scalar last)", '''
def rotate_vector(q, v):
    p = np.concatenate([v, [0.0]])
    return quatlib.multiply(quatlib.multiply(q, p), quatlib.conjugate(q))[:3]
''')
E(L, Q, "wrong", "forgot return", '''
def rotate_vector(q, v):
    p = np.concatenate([[0.0], v])
    out = quatlib.multiply(quatlib.multiply(q, p), quatlib.conjugate(q))[1:]
''')
E(L, Q, "wrong", "off-by-one: returns components [0:3]", '''
def rotate_vector(q, v):
    p = np.concatenate([[0.0], v])
    return quatlib.multiply(quatlib.multiply(q, p), quatlib.conjugate(q))[0:3]
''')
E(L, Q, "wrong", "elementwise np.multiply instead of the quaternion product", '''
def rotate_vector(q, v):
    p = np.concatenate([[0.0], v])
    return np.multiply(np.multiply(q, p), quatlib.conjugate(q))[1:]
''')
E(L, Q, "right", "sandwich, np.r_, list output", '''
def rotate_vector(q, v):
    out = quatlib.multiply(q, quatlib.multiply(np.r_[0.0, v], quatlib.conjugate(q)))
    return list(out[1:])
''')
E(L, Q, "right", "docstring mentions quatlib.rotate; helper named my_rotate", '''
def my_rotate(q, v):
    """The sandwich q v q^-1, as quatlib.rotate does it (without calling quatlib.rotate)."""
    pure = np.hstack([0.0, v])
    return quatlib.multiply(quatlib.multiply(q, pure), quatlib.conjugate(q))[1:]

def rotate_vector(q, v):
    return my_rotate(q, v)
''')
E(L, Q, "right", "tuple of the three components", '''
def rotate_vector(q, v):
    qc = quatlib.conjugate(q)
    w, x, y, z = quatlib.multiply(quatlib.multiply(q, [0, v[0], v[1], v[2]]), qc)
    return (x, y, z)
''')

# ---------------------------------------------------------------- Lesson 03 q2
L, Q = "03", "q2"
PRE = '''roll = quatlib.from_axis_angle([1, 0, 0], np.radians(90))
yaw = quatlib.from_axis_angle([0, 0, 1], np.radians(90))
'''
for line, note in [("roll_then_yaw = quatlib.multiply(roll, yaw)", "left unchanged (yaw applied first)"),
                   ("roll_then_yaw = np.multiply(yaw, roll)", "elementwise product"),
                   ("roll_then_yaw = yaw * roll", "numpy * is elementwise"),
                   ("roll_then_yaw = quatlib.conjugate(quatlib.multiply(yaw, roll))", "conjugated: the inverse rotation"),
                   ("roll_then_yaw = quatlib.multiply(quatlib.conjugate(roll), yaw)", "q^-1 on the wrong quaternion"),
                   ("roll_then_yaw = quatlib.multiply(yaw, quatlib.conjugate(roll))", "roll by -90"),
                   ("roll_then_yaw = yaw + roll", "adds the quaternions"),
                   ("roll_then_yaw = quatlib.multiply(quatlib.multiply(yaw, roll), quatlib.conjugate(yaw))",
                    "sandwiches roll by yaw (conjugation) instead of composing")]:
    E(L, Q, "wrong", note, PRE + line)
E(L, Q, "wrong", "fixed the order but degrees passed to from_axis_angle", '''
roll = quatlib.from_axis_angle([1, 0, 0], 90)
yaw = quatlib.from_axis_angle([0, 0, 1], 90)
roll_then_yaw = quatlib.multiply(yaw, roll)
''')
for line, note in [("roll_then_yaw = quatlib.multiply(yaw, roll)", "product order swapped: yaw applied after roll"),
                   ("roll_then_yaw = -quatlib.multiply(yaw, roll)", "negative: same rotation"),
                   ("roll_then_yaw = list(quatlib.multiply(yaw, roll))", "as a list"),
                   ("roll_then_yaw = quatlib.from_euler('ZYX', np.radians([90, 0, 90]))", "via from_euler, intrinsic ZYX = Rz Ry Rx"),
                   ("roll_then_yaw = [0.5, 0.5, 0.5, 0.5]", "the numbers by hand")]:
    E(L, Q, "right", note, PRE + line)

# ---------------------------------------------------------------- Lesson 03 q3
L, Q = "03", "q3"
E(L, Q, "wrong", "no sign flip: angle exceeds pi for w < 0", '''
def axis_and_angle(q):
    angle = 2 * np.arccos(np.clip(q[0], -1, 1))
    axis = q[1:] / np.linalg.norm(q[1:])
    return axis, angle
''')
E(L, Q, "wrong", "abs(w) for the angle but axis not flipped", '''
def axis_and_angle(q):
    angle = 2 * np.arccos(np.clip(abs(q[0]), -1, 1))
    axis = q[1:] / np.linalg.norm(q[1:])
    return axis, angle
''')
E(L, Q, "wrong", "axis not normalised (vector part itself)", '''
def axis_and_angle(q):
    if q[0] < 0:
        q = -q
    return q[1:], 2 * np.arccos(q[0])
''')
E(L, Q, "wrong", "half angle: arccos(w) without the 2", '''
def axis_and_angle(q):
    if q[0] < 0:
        q = -q
    return q[1:] / np.linalg.norm(q[1:]), np.arccos(q[0])
''')
E(L, Q, "wrong", "degrees", '''
def axis_and_angle(q):
    if q[0] < 0:
        q = -q
    return q[1:] / np.linalg.norm(q[1:]), np.degrees(2 * np.arccos(q[0]))
''')
E(L, Q, "wrong", "order swapped: (angle, axis)", '''
def axis_and_angle(q):
    if q[0] < 0:
        q = -q
    return 2 * np.arccos(q[0]), q[1:] / np.linalg.norm(q[1:])
''')
E(L, Q, "wrong", "returns the rotation vector (one thing)", '''
def axis_and_angle(q):
    if q[0] < 0:
        q = -q
    return 2 * np.arccos(q[0]) * q[1:] / np.linalg.norm(q[1:])
''')
E(L, Q, "wrong", "flips the vector part only (negating the wrong components)", '''
def axis_and_angle(q):
    v = q[1:]
    if q[0] < 0:
        v = -v
    return v / np.linalg.norm(v), 2 * np.arccos(q[0])
''')
E(L, Q, "wrong", "divides by sin(angle) instead of sin(angle/2)", '''
def axis_and_angle(q):
    if q[0] < 0:
        q = -q
    angle = 2 * np.arccos(q[0])
    return q[1:] / np.sin(angle), angle
''')
E(L, Q, "right", "arccos of |w| with the axis from the sign of w, returned as a list (added by the author of the checks: the reviewer's third right answer called a function the final prompt forbids)", '''
def axis_and_angle(q):
    q = np.asarray(q, dtype=float)
    sign = 1.0 if q[0] >= 0 else -1.0
    v = sign * q[1:]
    return [v / np.linalg.norm(v), 2 * np.arccos(min(abs(q[0]), 1.0))]
''')
E(L, Q, "right", "flip then arctan2 of |v| and w, list", '''
def axis_and_angle(q):
    q = quatlib.canonical(q)
    s = np.linalg.norm(q[1:])
    return [q[1:] / s, 2 * np.arctan2(s, q[0])]
''')
E(L, Q, "wrong", "calls quatlib.to_axis_angle, which the prompt forbids", '''
def axis_and_angle(q):
    return quatlib.to_axis_angle(q)
''')
E(L, Q, "right", "np.sign of w, axis as a list", '''
def axis_and_angle(q):
    sgn = 1.0 if q[0] >= 0 else -1.0
    v = sgn * q[1:]
    angle = 2 * np.arccos(np.clip(sgn * q[0], -1.0, 1.0))
    return (list(v / np.linalg.norm(v)), angle)
''')

# ---------------------------------------------------------------- Lesson 04 q1
L, Q = "04", "q1"
GOOD_M = '''    w, x, y, z = q
    return np.array([[1 - 2*(y*y + z*z), 2*(x*y - w*z), 2*(x*z + w*y)],
                     [2*(x*y + w*z), 1 - 2*(x*x + z*z), 2*(y*z - w*x)],
                     [2*(x*z - w*y), 2*(y*z + w*x), 1 - 2*(x*x + y*y)]])'''
E(L, Q, "wrong", "transposed matrix (signs of the w terms swapped)", '''
def quaternion_to_matrix(q):
''' + GOOD_M + '''.T
''')
E(L, Q, "wrong", "factor 2 missing on the off-diagonal terms", '''
def quaternion_to_matrix(q):
    w, x, y, z = q
    return np.array([[1 - 2*(y*y + z*z), x*y - w*z, x*z + w*y],
                     [x*y + w*z, 1 - 2*(x*x + z*z), y*z - w*x],
                     [x*z - w*y, y*z + w*x, 1 - 2*(x*x + y*y)]])
''')
E(L, Q, "wrong", "reads q as [x, y, z, w]", '''
def quaternion_to_matrix(q):
    x, y, z, w = q
    return np.array([[1 - 2*(y*y + z*z), 2*(x*y - w*z), 2*(x*z + w*y)],
                     [2*(x*y + w*z), 1 - 2*(x*x + z*z), 2*(y*z - w*x)],
                     [2*(x*z - w*y), 2*(y*z + w*x), 1 - 2*(x*x + y*y)]])
''')
E(L, Q, "wrong", "calls quatlib.to_matrix", '''
def quaternion_to_matrix(q):
    return quatlib.to_matrix(q)
''')
E(L, Q, "wrong", "columns from quatlib.rotate", '''
def quaternion_to_matrix(q):
    return np.column_stack([quatlib.rotate(q, e) for e in np.eye(3)])
''')
E(L, Q, "wrong", "flat 9 numbers", '''
def quaternion_to_matrix(q):
    w, x, y, z = q
    return np.array([1 - 2*(y*y + z*z), 2*(x*y - w*z), 2*(x*z + w*y),
                     2*(x*y + w*z), 1 - 2*(x*x + z*z), 2*(y*z - w*x),
                     2*(x*z - w*y), 2*(y*z + w*x), 1 - 2*(x*x + y*y)])
''')
E(L, Q, "wrong", "diagonal with + instead of 1 - 2(...)", '''
def quaternion_to_matrix(q):
    w, x, y, z = q
    return np.array([[1 + 2*(y*y + z*z), 2*(x*y - w*z), 2*(x*z + w*y)],
                     [2*(x*y + w*z), 1 + 2*(x*x + z*z), 2*(y*z - w*x)],
                     [2*(x*z - w*y), 2*(y*z + w*x), 1 + 2*(x*x + y*y)]])
''')
E(L, Q, "wrong", "rows from rotated basis vectors (builds M^T)", '''
def quaternion_to_matrix(q):
    rows = []
    for e in np.eye(3):
        p = quatlib.multiply(quatlib.multiply(q, np.r_[0.0, e]), quatlib.conjugate(q))
        rows.append(p[1:])
    return np.array(rows)
''')
E(L, Q, "wrong", "forgot return", '''
def quaternion_to_matrix(q):
    w, x, y, z = q
    M = np.array([[1 - 2*(y*y + z*z), 2*(x*y - w*z), 2*(x*z + w*y)],
                  [2*(x*y + w*z), 1 - 2*(x*x + z*z), 2*(y*z - w*x)],
                  [2*(x*z - w*y), 2*(y*z + w*x), 1 - 2*(x*x + y*y)]])
''')
E(L, Q, "right", "the formula, nested lists", '''
def quaternion_to_matrix(q):
    w, x, y, z = q
    return [[1 - 2*(y*y + z*z), 2*(x*y - w*z), 2*(x*z + w*y)],
            [2*(x*y + w*z), 1 - 2*(x*x + z*z), 2*(y*z - w*x)],
            [2*(x*z - w*y), 2*(y*z + w*x), 1 - 2*(x*x + y*y)]]
''')
E(L, Q, "right", "homogeneous form w^2+x^2-y^2-z^2 on the diagonal", '''
def quaternion_to_matrix(q):
    w, x, y, z = q
    return np.array([[w*w + x*x - y*y - z*z, 2*(x*y - w*z), 2*(x*z + w*y)],
                     [2*(x*y + w*z), w*w - x*x + y*y - z*z, 2*(y*z - w*x)],
                     [2*(x*z - w*y), 2*(y*z + w*x), w*w - x*x - y*y + z*z]])
''')
E(L, Q, "right", "columns by the sandwich of the basis vectors", '''
def quaternion_to_matrix(q):
    cols = [quatlib.multiply(quatlib.multiply(q, np.r_[0.0, e]), quatlib.conjugate(q))[1:]
            for e in np.eye(3)]
    return np.column_stack(cols)
''')
E(L, Q, "right", "vector form: (w^2 - v.v) I + 2 v v^T + 2 w [v]x", '''
def quaternion_to_matrix(q):
    """My own to_matrix (not quatlib.to_matrix)."""
    w, v = q[0], np.asarray(q[1:])
    K = np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])
    return (w * w - v @ v) * np.eye(3) + 2 * np.outer(v, v) + 2 * w * K
''')

# ---------------------------------------------------------------- Lesson 04 q2
L, Q = "04", "q2"
E(L, Q, "wrong", "naive trace-only method: fails at 180 degrees (divides by ~0)", '''
def matrix_to_quaternion(M):
    w = np.sqrt(max(1 + np.trace(M), 0)) / 2
    return np.array([w, (M[2, 1] - M[1, 2]) / (4 * w), (M[0, 2] - M[2, 0]) / (4 * w),
                     (M[1, 0] - M[0, 1]) / (4 * w)])
''')
E(L, Q, "wrong", "off-diagonal differences with the wrong sign (reads M^T): conjugate", '''
def matrix_to_quaternion(M):
    M = np.asarray(M).T
    t = np.trace(M)
    c = np.argmax([t, M[0, 0], M[1, 1], M[2, 2]])
    if c == 0:
        w = np.sqrt(1 + t) / 2
        return np.array([w, (M[2, 1] - M[1, 2]) / (4 * w), (M[0, 2] - M[2, 0]) / (4 * w), (M[1, 0] - M[0, 1]) / (4 * w)])
    if c == 1:
        x = np.sqrt(1 + M[0, 0] - M[1, 1] - M[2, 2]) / 2
        return np.array([(M[2, 1] - M[1, 2]) / (4 * x), x, (M[0, 1] + M[1, 0]) / (4 * x), (M[0, 2] + M[2, 0]) / (4 * x)])
    if c == 2:
        y = np.sqrt(1 - M[0, 0] + M[1, 1] - M[2, 2]) / 2
        return np.array([(M[0, 2] - M[2, 0]) / (4 * y), (M[0, 1] + M[1, 0]) / (4 * y), y, (M[1, 2] + M[2, 1]) / (4 * y)])
    z = np.sqrt(1 - M[0, 0] - M[1, 1] + M[2, 2]) / 2
    return np.array([(M[1, 0] - M[0, 1]) / (4 * z), (M[0, 2] + M[2, 0]) / (4 * z), (M[1, 2] + M[2, 1]) / (4 * z), z])
''')
E(L, Q, "wrong", "divides by 2 times the largest instead of 4 times", '''
def matrix_to_quaternion(M):
    t = np.trace(M)
    c = np.argmax([t, M[0, 0], M[1, 1], M[2, 2]])
    if c == 0:
        w = np.sqrt(1 + t) / 2
        return np.array([w, (M[2, 1] - M[1, 2]) / (2 * w), (M[0, 2] - M[2, 0]) / (2 * w), (M[1, 0] - M[0, 1]) / (2 * w)])
    if c == 1:
        x = np.sqrt(1 + M[0, 0] - M[1, 1] - M[2, 2]) / 2
        return np.array([(M[2, 1] - M[1, 2]) / (2 * x), x, (M[0, 1] + M[1, 0]) / (2 * x), (M[0, 2] + M[2, 0]) / (2 * x)])
    if c == 2:
        y = np.sqrt(1 - M[0, 0] + M[1, 1] - M[2, 2]) / 2
        return np.array([(M[0, 2] - M[2, 0]) / (2 * y), (M[0, 1] + M[1, 0]) / (2 * y), y, (M[1, 2] + M[2, 1]) / (2 * y)])
    z = np.sqrt(1 - M[0, 0] - M[1, 1] + M[2, 2]) / 2
    return np.array([(M[1, 0] - M[0, 1]) / (2 * z), (M[0, 2] + M[2, 0]) / (2 * z), (M[1, 2] + M[2, 1]) / (2 * z), z])
''')
E(L, Q, "wrong", "forgot the square root (uses the squared component)", '''
def matrix_to_quaternion(M):
    t = np.trace(M)
    c = np.argmax([t, M[0, 0], M[1, 1], M[2, 2]])
    if c == 0:
        w = (1 + t) / 4
        return np.array([w, (M[2, 1] - M[1, 2]) / (4 * w), (M[0, 2] - M[2, 0]) / (4 * w), (M[1, 0] - M[0, 1]) / (4 * w)])
    if c == 1:
        x = (1 + M[0, 0] - M[1, 1] - M[2, 2]) / 4
        return np.array([(M[2, 1] - M[1, 2]) / (4 * x), x, (M[0, 1] + M[1, 0]) / (4 * x), (M[0, 2] + M[2, 0]) / (4 * x)])
    if c == 2:
        y = (1 - M[0, 0] + M[1, 1] - M[2, 2]) / 4
        return np.array([(M[0, 2] - M[2, 0]) / (4 * y), (M[0, 1] + M[1, 0]) / (4 * y), y, (M[1, 2] + M[2, 1]) / (4 * y)])
    z = (1 - M[0, 0] - M[1, 1] + M[2, 2]) / 4
    return np.array([(M[1, 0] - M[0, 1]) / (4 * z), (M[0, 2] + M[2, 0]) / (4 * z), (M[1, 2] + M[2, 1]) / (4 * z), z])
''')
E(L, Q, "wrong", "calls quatlib.from_matrix", '''
def matrix_to_quaternion(M):
    return quatlib.from_matrix(M)
''')
E(L, Q, "wrong", "quatlib.from_matrix through an alias", '''
fm = quatlib.from_matrix

def matrix_to_quaternion(M):
    return fm(M)
''')
E(L, Q, "wrong", "only handles the w-largest and x-largest cases (y, z cases fall back to w)", '''
def matrix_to_quaternion(M):
    t = np.trace(M)
    if M[0, 0] > t and M[0, 0] > M[1, 1] and M[0, 0] > M[2, 2]:
        x = np.sqrt(1 + M[0, 0] - M[1, 1] - M[2, 2]) / 2
        return np.array([(M[2, 1] - M[1, 2]) / (4 * x), x, (M[0, 1] + M[1, 0]) / (4 * x), (M[0, 2] + M[2, 0]) / (4 * x)])
    w = np.sqrt(max(1 + t, 1e-300)) / 2
    return np.array([w, (M[2, 1] - M[1, 2]) / (4 * w), (M[0, 2] - M[2, 0]) / (4 * w), (M[1, 0] - M[0, 1]) / (4 * w)])
''')
E(L, Q, "wrong", "y and z diagonal combinations swapped (off-by-one in indexing)", '''
def matrix_to_quaternion(M):
    t = np.trace(M)
    c = np.argmax([t, M[0, 0], M[1, 1], M[2, 2]])
    if c == 0:
        w = np.sqrt(1 + t) / 2
        return np.array([w, (M[2, 1] - M[1, 2]) / (4 * w), (M[0, 2] - M[2, 0]) / (4 * w), (M[1, 0] - M[0, 1]) / (4 * w)])
    if c == 1:
        x = np.sqrt(1 + M[0, 0] - M[1, 1] - M[2, 2]) / 2
        return np.array([(M[2, 1] - M[1, 2]) / (4 * x), x, (M[0, 1] + M[1, 0]) / (4 * x), (M[0, 2] + M[2, 0]) / (4 * x)])
    if c == 2:
        y = np.sqrt(1 - M[0, 0] - M[1, 1] + M[2, 2]) / 2
        return np.array([(M[0, 2] - M[2, 0]) / (4 * y), (M[0, 1] + M[1, 0]) / (4 * y), y, (M[1, 2] + M[2, 1]) / (4 * y)])
    z = np.sqrt(1 - M[0, 0] + M[1, 1] - M[2, 2]) / 2
    return np.array([(M[1, 0] - M[0, 1]) / (4 * z), (M[0, 2] + M[2, 0]) / (4 * z), (M[1, 2] + M[2, 1]) / (4 * z), z])
''')
E(L, Q, "wrong", "quatlib.from_matrix_naive: refuses 180-degree matrices", '''
def matrix_to_quaternion(M):
    return quatlib.from_matrix_naive(M)
''')
STABLE = '''def matrix_to_quaternion(M):
    t = np.trace(M)
    c = int(np.argmax([t, M[0, 0], M[1, 1], M[2, 2]]))
    if c == 0:
        w = np.sqrt(1 + t) / 2
        q = [w, (M[2, 1] - M[1, 2]) / (4 * w), (M[0, 2] - M[2, 0]) / (4 * w), (M[1, 0] - M[0, 1]) / (4 * w)]
    elif c == 1:
        x = np.sqrt(1 + M[0, 0] - M[1, 1] - M[2, 2]) / 2
        q = [(M[2, 1] - M[1, 2]) / (4 * x), x, (M[0, 1] + M[1, 0]) / (4 * x), (M[0, 2] + M[2, 0]) / (4 * x)]
    elif c == 2:
        y = np.sqrt(1 - M[0, 0] + M[1, 1] - M[2, 2]) / 2
        q = [(M[0, 2] - M[2, 0]) / (4 * y), (M[0, 1] + M[1, 0]) / (4 * y), y, (M[1, 2] + M[2, 1]) / (4 * y)]
    else:
        z = np.sqrt(1 - M[0, 0] - M[1, 1] + M[2, 2]) / 2
        q = [(M[1, 0] - M[0, 1]) / (4 * z), (M[0, 2] + M[2, 0]) / (4 * z), (M[1, 2] + M[2, 1]) / (4 * z), z]
'''
E(L, Q, "right", "Shepperd's method, list output", STABLE + "    return q\n")
E(L, Q, "right", "Shepperd's method, negated and normalised (either sign)", STABLE +
  "    q = -np.array(q)\n    return q / np.linalg.norm(q)\n")
E(L, Q, "right", "all four squares at once, pick the largest; docstring mentions quatlib.from_matrix", '''
def matrix_to_quaternion(M):
    """Stable like quatlib.from_matrix (which I do not call)."""
    M = np.asarray(M, float)
    d = np.diag(M)
    sq = np.array([1 + d.sum(), 1 + d[0] - d[1] - d[2], 1 - d[0] + d[1] - d[2], 1 - d[0] - d[1] + d[2]]) / 4
    k = int(np.argmax(sq))
    big = np.sqrt(sq[k])
    s = 4 * big
    w_ = M[2, 1] - M[1, 2]; x_ = M[0, 2] - M[2, 0]; y_ = M[1, 0] - M[0, 1]
    xy = M[0, 1] + M[1, 0]; xz = M[0, 2] + M[2, 0]; yz = M[1, 2] + M[2, 1]
    table = [[big, w_ / s, x_ / s, y_ / s],
             [w_ / s, big, xy / s, xz / s],
             [x_ / s, xy / s, big, yz / s],
             [y_ / s, xz / s, yz / s, big]]
    return tuple(table[k])
''')

# ---------------------------------------------------------------- Lesson 04 q3 (b)
choice("04", "q3", "answer_q3", "b", [
    ('"a"', "thinks the transpose is the same rotation"),
    ('"A"', "same, upper case"),
    ('"c"', "thinks transposing doubles the angle"),
    ('"d"', "thinks the transpose is not a rotation"),
    ('"(d)"', "same, parentheses"),
    ('"-a"', "writes the answer as a formula"),
    ('"ab"', "both: 'same axis'"),
])

# ---------------------------------------------------------------- Lesson 05 q1
L, Q = "05", "q1"
E(L, Q, "wrong", "no abs: the long way round for p.q < 0", '''
def rotation_angle_between(p, q):
    return 2 * np.arccos(np.clip(np.dot(p, q), -1, 1))
''')
E(L, Q, "wrong", "forgot the factor 2 (4D angle)", '''
def rotation_angle_between(p, q):
    return np.arccos(np.clip(abs(np.dot(p, q)), -1, 1))
''')
E(L, Q, "wrong", "no clip: NaN when |p.q| rounds above 1", '''
def rotation_angle_between(p, q):
    return 2 * np.arccos(abs(np.dot(p, q)))
''')
E(L, Q, "wrong", "degrees", '''
def rotation_angle_between(p, q):
    return np.degrees(2 * np.arccos(np.clip(abs(np.dot(p, q)), 0, 1)))
''')
E(L, Q, "wrong", "arccos without abs, no factor 2", '''
def rotation_angle_between(p, q):
    return np.arccos(np.clip(np.dot(p, q), -1, 1))
''')
E(L, Q, "wrong", "flips the result instead of the dot: pi - angle when negative", '''
def rotation_angle_between(p, q):
    d = np.dot(p, q)
    a = 2 * np.arccos(np.clip(abs(d), 0, 1))
    return np.pi - a if d < 0 else a
''')
E(L, Q, "wrong", "elementwise product, sum missing (returns 4 numbers)", '''
def rotation_angle_between(p, q):
    return 2 * np.arccos(np.clip(np.abs(p * q), 0, 1))
''')
E(L, Q, "wrong", "forgot return", '''
def rotation_angle_between(p, q):
    angle = 2 * np.arccos(np.clip(abs(np.dot(p, q)), 0, 1))
''')
E(L, Q, "wrong", "uses only the w components", '''
def rotation_angle_between(p, q):
    return 2 * np.arccos(np.clip(abs(p[0] * q[0]), 0, 1))
''')
E(L, Q, "right", "abs, clip with min, numpy scalar", '''
def rotation_angle_between(p, q):
    return 2 * np.arccos(min(1.0, abs(float(np.dot(p, q)))))
''')
E(L, Q, "right", "arctan2 form", '''
def rotation_angle_between(p, q):
    d = abs(np.dot(p, q))
    return 2 * np.arctan2(np.sqrt(max(0.0, 1 - d * d)), d)
''')
E(L, Q, "right", "flip q when the dot is negative, then arccos", '''
def rotation_angle_between(p, q):
    d = np.sum(np.multiply(p, q))
    if d < 0:
        d = -d
    return 2 * np.arccos(np.clip(d, -1.0, 1.0))
''')
E(L, Q, "wrong", "calls quatlib.angle_between, which the prompt forbids", '''
def rotation_angle_between(p, q):
    return quatlib.angle_between(p, q)
''')

# ---------------------------------------------------------------- Lesson 05 q2 (73.74)
L, Q = "05", "q2"
for val, note in [("143.13", "no abs: 2 arccos(-0.8), the long way"),
                  ("36.87", "forgot the factor 2"),
                  ("106.26", "180 - 73.74"),
                  ("1.287", "radians"),
                  ("71.57", "arccos(-0.8) halved"),
                  ("216.87", "360 - 143.13"),
                  ("np.degrees(np.arccos(-0.8))", "arccos(p.q) in degrees, no factor 2, no abs"),
                  ("147.48", "4 arccos(0.8)")]:
    E(L, Q, "wrong", note, f"angle_q2 = {val}")
for val, note in [("73.74", "rounded"), ("np.degrees(2 * np.arccos(0.8))", "computed"),
                  ("73.7", "within 0.1"), ("np.float64(73.7398)", "numpy scalar")]:
    E(L, Q, "right", note, f"angle_q2 = {val}")

choice("05", "q3", "answer_q3", "c", [
    ('"a"', "thinks w >= 0 puts them all in one hemisphere of every pair"),
    ('"A"', "same, upper case"),
    ('"b"', "thinks only w = 0 is a problem"),
    ('"(b)"', "same, parentheses"),
    ('"d"', "confuses with |q| = 1"),
    ('"ab"', "two letters"),
    ("True", "a boolean instead of the letter"),
])

# ---------------------------------------------------------------- Lesson 06 q1
L, Q = "06", "q1"
SL_BODY = '''    d = np.dot(a, b)
    if d < 0:
        b, d = -b, -d
    theta = np.arccos(np.clip(d, -1, 1))
    if theta < 1e-9:
        return (1 - t) * a + t * b
    return (np.sin((1 - t) * theta) * a + np.sin(t * theta) * b) / np.sin(theta)
'''
E(L, Q, "wrong", "no sign flip: the long way when a.b < 0", '''
def my_slerp(a, b, t):
    theta = np.arccos(np.clip(np.dot(a, b), -1, 1))
    if theta < 1e-9:
        return (1 - t) * a + t * b
    return (np.sin((1 - t) * theta) * a + np.sin(t * theta) * b) / np.sin(theta)
''')
E(L, Q, "wrong", "negates a instead of b (result starts at -a)", '''
def my_slerp(a, b, t):
    d = np.dot(a, b)
    if d < 0:
        a, d = -a, -d
    theta = np.arccos(np.clip(d, -1, 1))
    if theta < 1e-9:
        return (1 - t) * a + t * b
    return (np.sin((1 - t) * theta) * a + np.sin(t * theta) * b) / np.sin(theta)
''')
E(L, Q, "wrong", "divides by sin(theta) = 0 when a = b (NaN)", '''
def my_slerp(a, b, t):
    d = np.dot(a, b)
    if d < 0:
        b, d = -b, -d
    theta = np.arccos(np.clip(d, -1, 1))
    return (np.sin((1 - t) * theta) * a + np.sin(t * theta) * b) / np.sin(theta)
''')
E(L, Q, "wrong", "weights swapped (runs from b to a)", '''
def my_slerp(a, b, t):
    d = np.dot(a, b)
    if d < 0:
        b, d = -b, -d
    theta = np.arccos(np.clip(d, -1, 1))
    if theta < 1e-9:
        return (1 - t) * b + t * a
    return (np.sin(t * theta) * a + np.sin((1 - t) * theta) * b) / np.sin(theta)
''')
E(L, Q, "wrong", "theta is the 3D angle (2 arccos), not the 4D one", '''
def my_slerp(a, b, t):
    d = np.dot(a, b)
    if d < 0:
        b, d = -b, -d
    theta = 2 * np.arccos(np.clip(d, -1, 1))
    if theta < 1e-9:
        return (1 - t) * a + t * b
    return (np.sin((1 - t) * theta) * a + np.sin(t * theta) * b) / np.sin(theta)
''')
E(L, Q, "wrong", "nlerp instead of slerp", '''
def my_slerp(a, b, t):
    if np.dot(a, b) < 0:
        b = -b
    m = (1 - t) * a + t * b
    return m / np.linalg.norm(m)
''')
E(L, Q, "wrong", "calls quatlib.slerp", '''
def my_slerp(a, b, t):
    return quatlib.slerp(a, b, t)
''')
E(L, Q, "wrong", "quatlib.slerp through a module-level alias", '''
from quatlib import slerp as s

def my_slerp(a, b, t):
    return s(a, b, t)
''')
E(L, Q, "wrong", "quatlib.slerp via import inside the function", '''
def my_slerp(a, b, t):
    import quatlib as ql
    return ql.slerp(a, b, t, shortest=True)
''')
E(L, Q, "wrong", "quatlib.interpolate", '''
def my_slerp(a, b, t):
    if np.dot(a, b) < 0:
        b = -b
    return quatlib.interpolate(np.array([a, b]), t, "slerp")
''')
E(L, Q, "wrong", "special-cases a.b > 0.999 by returning a (wrong for nearby b)", '''
def my_slerp(a, b, t):
    d = np.dot(a, b)
    if d < 0:
        b, d = -b, -d
    if d > 0.999:
        return a
    theta = np.arccos(d)
    return (np.sin((1 - t) * theta) * a + np.sin(t * theta) * b) / np.sin(theta)
''')
E(L, Q, "wrong", "forgot return in the main branch", '''
def my_slerp(a, b, t):
    d = np.dot(a, b)
    if d < 0:
        b, d = -b, -d
    theta = np.arccos(np.clip(d, -1, 1))
    if theta < 1e-9:
        return a
    q = (np.sin((1 - t) * theta) * a + np.sin(t * theta) * b) / np.sin(theta)
''')
E(L, Q, "right", "the formula with a small-angle branch", "def my_slerp(a, b, t):\n" + SL_BODY)
E(L, Q, "right", "np.sinc weights, list output, docstring mentions quatlib.slerp", '''
def my_slerp(a, b, t):
    """My own quatlib.slerp (shortest=True)."""
    if np.dot(a, b) < 0:
        b = -b
    theta = 2 * np.arctan2(np.linalg.norm(a - b), np.linalg.norm(a + b))
    wa = (1 - t) * np.sinc((1 - t) * theta / np.pi) / np.sinc(theta / np.pi)
    wb = t * np.sinc(t * theta / np.pi) / np.sinc(theta / np.pi)
    return list(wa * a + wb * b)
''')
E(L, Q, "wrong", "slerp as a (a^-1 b)^t with quatlib.power, which the prompt forbids", '''
def my_slerp(a, b, t):
    b = b if np.dot(a, b) >= 0 else -b
    return quatlib.multiply(a, quatlib.power(quatlib.multiply(quatlib.conjugate(a), b), t))
''')
E(L, Q, "right", "helper named slerp_weights; np.where for the sign", '''
def slerp_weights(theta, t):
    if np.sin(theta) < 1e-12:
        return 1 - t, t
    return np.sin((1 - t) * theta) / np.sin(theta), np.sin(t * theta) / np.sin(theta)

def my_slerp(a, b, t):
    b = np.where(np.dot(a, b) < 0, -b, b)
    theta = np.arccos(np.clip(np.dot(a, b), -1.0, 1.0))
    wa, wb = slerp_weights(theta, t)
    return tuple(wa * a + wb * b)
''')

# ---------------------------------------------------------------- Lesson 06 q2
L, Q = "06", "q2"
E(L, Q, "wrong", "normalises but never flips", '''
def fixed_nlerp(a, b, t):
    m = (1 - t) * a + t * b
    return m / np.linalg.norm(m)
''')
E(L, Q, "wrong", "flips but never normalises", '''
def fixed_nlerp(a, b, t):
    if np.dot(a, b) < 0:
        b = -b
    return (1 - t) * a + t * b
''')
E(L, Q, "wrong", "flips a instead of b (result is -nlerp)", '''
def fixed_nlerp(a, b, t):
    if np.dot(a, b) < 0:
        a = -a
    m = (1 - t) * a + t * b
    return m / np.linalg.norm(m)
''')
E(L, Q, "wrong", "flips when a.b > 0 (condition reversed)", '''
def fixed_nlerp(a, b, t):
    if np.dot(a, b) > 0:
        b = -b
    m = (1 - t) * a + t * b
    return m / np.linalg.norm(m)
''')
E(L, Q, "wrong", "divides by the squared norm", '''
def fixed_nlerp(a, b, t):
    if np.dot(a, b) < 0:
        b = -b
    m = (1 - t) * a + t * b
    return m / np.dot(m, m)
''')
E(L, Q, "wrong", "slerp instead of nlerp", '''
def fixed_nlerp(a, b, t):
    return quatlib.slerp(a, b, t)
''')
E(L, Q, "wrong", "forgot return", '''
def fixed_nlerp(a, b, t):
    if np.dot(a, b) < 0:
        b = -b
    m = (1 - t) * a + t * b
    m = m / np.linalg.norm(m)
''')
E(L, Q, "wrong", "weights swapped", '''
def fixed_nlerp(a, b, t):
    if np.dot(a, b) < 0:
        b = -b
    m = t * a + (1 - t) * b
    return m / np.linalg.norm(m)
''')
E(L, Q, "wrong", "canonicalises the result (sign of a lost)", '''
def fixed_nlerp(a, b, t):
    if np.dot(a, b) < 0:
        b = -b
    m = (1 - t) * a + t * b
    return quatlib.canonical(m / np.linalg.norm(m))
''')
E(L, Q, "right", "flip b, normalise with quatlib.normalize", '''
def fixed_nlerp(a, b, t):
    if np.dot(a, b) < 0:
        b = -b
    return quatlib.normalize((1 - t) * a + t * b)
''')
E(L, Q, "right", "np.sign-free: multiply b by the sign, list output", '''
def fixed_nlerp(a, b, t):
    s = 1.0 if a @ b >= 0 else -1.0
    m = (1 - t) * a + t * s * b
    return list(m / np.sqrt(np.sum(m ** 2)))
''')
E(L, Q, "wrong", "calls quatlib.nlerp, which the prompt forbids", '''
def fixed_nlerp(a, b, t):
    return quatlib.nlerp(a, b, t)
''')
E(L, Q, "right", "lerp then normalise via quatlib", '''
def fixed_nlerp(a, b, t):
    b = -b if np.dot(a, b) < 0 else b
    m = quatlib.lerp(a, b, t)
    return m / quatlib.norm(m)
''')

# ---------------------------------------------------------------- Lesson 06 q3 (0.9659)
L, Q = "06", "q3"
for val, note in [("1", "thinks lerp stays on the sphere"), ("0.8660", "cos(30): the full 3D angle"),
                  ("0.5", "half"), ("0.9330", "cos^2(15)"), ("0.7071", "sqrt(1/2)"),
                  ("0.9914", "cos(7.5): halves twice"), ("0.9659 * 2", "doubled"),
                  ("np.cos(15)", "cos of 15 radians")]:
    E(L, Q, "wrong", note, f"length_q3 = {val}")
for val, note in [("0.9659", "4 decimals"), ("np.cos(np.radians(15))", "computed"),
                  ("np.linalg.norm(quatlib.lerp(quatlib.identity(), quatlib.from_axis_angle([0, 0, 1], np.pi / 3), 0.5))",
                   "computed with quatlib"),
                  ("np.sqrt((2 + np.sqrt(3)) / 4)", "closed form")]:
    E(L, Q, "right", note, f"length_q3 = {val}")

# ---------------------------------------------------------------- Lesson 07 q1
L, Q = "07", "q1"
E(L, Q, "wrong", "half angle (the rotation-vector formula)", '''
def pure_exp(v):
    phi = np.linalg.norm(v)
    if phi == 0:
        return np.array([1.0, 0, 0, 0])
    return np.concatenate([[np.cos(phi / 2)], v / phi * np.sin(phi / 2)])
''')
E(L, Q, "wrong", "divides by zero at v = 0 (NaN)", '''
def pure_exp(v):
    phi = np.linalg.norm(v)
    return np.concatenate([[np.cos(phi)], v / phi * np.sin(phi)])
''')
E(L, Q, "wrong", "returns the identity for |v| < 1e-3 (error up to 1e-3)", '''
def pure_exp(v):
    phi = np.linalg.norm(v)
    if phi < 1e-3:
        return np.array([1.0, 0, 0, 0])
    return np.concatenate([[np.cos(phi)], v / phi * np.sin(phi)])
''')
E(L, Q, "wrong", "clamps |v| to pi", '''
def pure_exp(v):
    phi = np.linalg.norm(v)
    if phi == 0:
        return np.array([1.0, 0, 0, 0])
    u = v / phi
    phi = min(phi, np.pi)
    return np.concatenate([[np.cos(phi)], u * np.sin(phi)])
''')
E(L, Q, "wrong", "u not normalised (v sin phi)", '''
def pure_exp(v):
    phi = np.linalg.norm(v)
    return np.concatenate([[np.cos(phi)], v * np.sin(phi)])
''')
E(L, Q, "wrong", "calls quatlib.exp", '''
def pure_exp(v):
    return quatlib.exp(np.concatenate([[0.0], v]))
''')
E(L, Q, "wrong", "quatlib.from_rotation_vector of 2v (forbidden)", '''
def pure_exp(v):
    return quatlib.from_rotation_vector(2 * np.asarray(v))
''')
E(L, Q, "wrong", "quatlib.exp through an alias", '''
qexp = quatlib.exp

def pure_exp(v):
    return qexp(np.r_[0.0, v])
''')
E(L, Q, "wrong", "canonicalises (w >= 0) for |v| > pi/2", '''
def pure_exp(v):
    phi = np.linalg.norm(v)
    if phi == 0:
        return np.array([1.0, 0, 0, 0])
    q = np.concatenate([[np.cos(phi)], v / phi * np.sin(phi)])
    return q if q[0] >= 0 else -q
''')
E(L, Q, "wrong", "first-order small-v branch for |v| < 1e-2 (not unit; error up to 5e-5, a tolerance test)", '''
def pure_exp(v):
    phi = np.linalg.norm(v)
    if phi < 1e-2:
        return np.concatenate([[1.0], v])
    return np.concatenate([[np.cos(phi)], v / phi * np.sin(phi)])
''')
E(L, Q, "right", "np.sinc handles v = 0", '''
def pure_exp(v):
    phi = np.linalg.norm(v)
    return np.concatenate([[np.cos(phi)], np.sinc(phi / np.pi) * np.asarray(v)])
''')
E(L, Q, "right", "Taylor branch for tiny v, list output", '''
def pure_exp(v):
    phi = np.sqrt(np.dot(v, v))
    if phi < 1e-8:
        s = 1 - phi * phi / 6
    else:
        s = np.sin(phi) / phi
    return [np.cos(phi), v[0] * s, v[1] * s, v[2] * s]
''')
E(L, Q, "right", "v = 0 returns the identity exactly; docstring mentions quatlib.exp", '''
def pure_exp(v):
    """Like quatlib.exp for a pure quaternion."""
    phi = np.linalg.norm(v)
    if phi == 0:
        return (1.0, 0.0, 0.0, 0.0)
    u = v / phi
    return (np.cos(phi), *(u * np.sin(phi)))
''')

# ---------------------------------------------------------------- Lesson 07 q2
L, Q = "07", "q2"
E(L, Q, "wrong", "forgot the factor 2 (log gives half the angle)", '''
def rotation_vector(q):
    if q[0] < 0:
        q = -q
    return quatlib.log(q)[1:]
''')
E(L, Q, "wrong", "no sign flip: angle above pi for w < 0", '''
def rotation_vector(q):
    return 2 * quatlib.log(q)[1:]
''')
E(L, Q, "wrong", "returns 4 numbers (the whole log)", '''
def rotation_vector(q):
    if q[0] < 0:
        q = -q
    return 2 * quatlib.log(q)
''')
E(L, Q, "wrong", "calls quatlib.to_rotation_vector", '''
def rotation_vector(q):
    return quatlib.to_rotation_vector(q)
''')
E(L, Q, "wrong", "quatlib.to_rotation_vector through an alias", '''
from quatlib import to_rotation_vector as rv

def rotation_vector(q):
    return rv(q)
''')
E(L, Q, "wrong", "negates only w (flips the wrong sign)", '''
def rotation_vector(q):
    if q[0] < 0:
        q = np.array([-q[0], q[1], q[2], q[3]])
    return 2 * quatlib.log(q)[1:]
''')
E(L, Q, "wrong", "off-by-one: log(q)[:3]", '''
def rotation_vector(q):
    if q[0] < 0:
        q = -q
    return 2 * quatlib.log(q)[:3]
''')
E(L, Q, "wrong", "forgot return", '''
def rotation_vector(q):
    if q[0] < 0:
        q = -q
    r = 2 * quatlib.log(q)[1:]
''')
E(L, Q, "wrong", "axis times the half angle from to_axis_angle misuse", '''
def rotation_vector(q):
    axis, angle = quatlib.to_axis_angle(q)
    return axis * angle / 2
''')
E(L, Q, "right", "canonical then 2 log", '''
def rotation_vector(q):
    return 2 * quatlib.log(quatlib.canonical(q))[1:]
''')
E(L, Q, "right", "flip by np.sign-like test, list output", '''
def rotation_vector(q):
    s = -1.0 if q[0] < 0 else 1.0
    return list(2.0 * quatlib.log(s * q)[1:])
''')
E(L, Q, "right", "tuple; docstring mentions quatlib.to_rotation_vector", '''
def rotation_vector(q):
    """Same as quatlib.to_rotation_vector, through the log."""
    if q[0] < 0:
        q = -q
    _, x, y, z = quatlib.log(q)
    return (2 * x, 2 * y, 2 * z)
''')

# ---------------------------------------------------------------- Lesson 07 q3 ([0,0,2])
L, Q = "07", "q3"
for val, note in [("[0, 0, 1]", "forgot that the rotation angle is twice the exponent"),
                  ("[0, 0, 0.5]", "halved instead of doubled"),
                  ("[2, 0, 0]", "wrong axis"),
                  ("[0, 0, -2]", "sign error"),
                  ("2", "a number, not 3 numbers"),
                  ("[0, 0, 0, 2]", "4 numbers (a pure quaternion)"),
                  ("[0, 0, 4]", "doubles twice"),
                  ("[[0], [0], [2]]", "3x1 column")]:
    E(L, Q, "wrong", note, f"omega_q3 = {val}")
for val, note in [("[0, 0, 2]", "list"), ("(0.0, 0.0, 2.0)", "tuple"),
                  ("np.array([0.0, 0.0, 2.0])", "array"), ("2 * np.array([0, 0, 1])", "computed")]:
    E(L, Q, "right", note, f"omega_q3 = {val}")

# ---------------------------------------------------------------- Lesson 08 q1
L, Q = "08", "q1"
E(L, Q, "wrong", "sign of the exponent: + instead of -", '''
def squad_control(q_prev, q, q_next):
    inv = quatlib.inverse(q)
    s = quatlib.log(quatlib.multiply(inv, q_prev)) + quatlib.log(quatlib.multiply(inv, q_next))
    return quatlib.multiply(q, quatlib.exp(s / 4))
''')
E(L, Q, "wrong", "divides by 2 instead of 4", '''
def squad_control(q_prev, q, q_next):
    inv = quatlib.inverse(q)
    s = quatlib.log(quatlib.multiply(inv, q_prev)) + quatlib.log(quatlib.multiply(inv, q_next))
    return quatlib.multiply(q, quatlib.exp(-s / 2))
''')
E(L, Q, "wrong", "q^-1 on the wrong side: log(q_prev q^-1)", '''
def squad_control(q_prev, q, q_next):
    inv = quatlib.inverse(q)
    s = quatlib.log(quatlib.multiply(q_prev, inv)) + quatlib.log(quatlib.multiply(q_next, inv))
    return quatlib.multiply(q, quatlib.exp(-s / 4))
''')
E(L, Q, "wrong", "product order: exp(...) q", '''
def squad_control(q_prev, q, q_next):
    inv = quatlib.inverse(q)
    s = quatlib.log(quatlib.multiply(inv, q_prev)) + quatlib.log(quatlib.multiply(inv, q_next))
    return quatlib.multiply(quatlib.exp(-s / 4), q)
''')
E(L, Q, "wrong", "canonicalises the result (sign matters)", '''
def squad_control(q_prev, q, q_next):
    inv = quatlib.inverse(q)
    s = quatlib.log(quatlib.multiply(inv, q_prev)) + quatlib.log(quatlib.multiply(inv, q_next))
    return quatlib.canonical(quatlib.multiply(q, quatlib.exp(-s / 4)))
''')
E(L, Q, "wrong", "calls quatlib.squad_controls", '''
def squad_control(q_prev, q, q_next):
    return quatlib.squad_controls(np.array([q_prev, q, q_next]))[1]
''')
E(L, Q, "wrong", "quatlib.squad_controls via import inside the function", '''
def squad_control(q_prev, q, q_next):
    import quatlib as ql
    return ql.squad_controls(np.stack([q_prev, q, q_next]))[1]
''')
E(L, Q, "wrong", "logs of the keys themselves, not of the relative rotations", '''
def squad_control(q_prev, q, q_next):
    s = quatlib.log(q_prev) + quatlib.log(q_next)
    return quatlib.multiply(q, quatlib.exp(-s / 4))
''')
E(L, Q, "wrong", "forgot return", '''
def squad_control(q_prev, q, q_next):
    inv = quatlib.inverse(q)
    s = quatlib.log(quatlib.multiply(inv, q_prev)) + quatlib.log(quatlib.multiply(inv, q_next))
    a = quatlib.multiply(q, quatlib.exp(-s / 4))
''')
E(L, Q, "wrong", "exp without the leading q (returns the offset only)", '''
def squad_control(q_prev, q, q_next):
    inv = quatlib.inverse(q)
    s = quatlib.log(quatlib.multiply(inv, q_prev)) + quatlib.log(quatlib.multiply(inv, q_next))
    return quatlib.exp(-s / 4)
''')
E(L, Q, "right", "the formula, * -0.25", '''
def squad_control(q_prev, q, q_next):
    inv = quatlib.inverse(q)
    lp = quatlib.log(quatlib.multiply(inv, q_prev))
    ln = quatlib.log(quatlib.multiply(inv, q_next))
    return quatlib.multiply(q, quatlib.exp(-0.25 * (lp + ln)))
''')
E(L, Q, "right", "list output; helper named my_squad_controls", '''
def my_squad_controls(q_prev, q, q_next):
    """Like quatlib.squad_controls for one interior key."""
    inv = quatlib.inverse(q)
    total = np.add(quatlib.log(quatlib.multiply(inv, q_prev)), quatlib.log(quatlib.multiply(inv, q_next)))
    return list(quatlib.multiply(q, quatlib.exp(np.divide(-total, 4))))

squad_control = my_squad_controls
''')
E(L, Q, "right", "tuple of floats, -tangent / 4.0", '''
def squad_control(q_prev, q, q_next):
    inv = quatlib.inverse(q)
    tangent = quatlib.log(quatlib.multiply(inv, q_prev)) + quatlib.log(quatlib.multiply(inv, q_next))
    a = quatlib.multiply(q, quatlib.exp(-tangent / 4.0))
    return tuple(float(c) for c in a)
''')

# ---------------------------------------------------------------- Lesson 08 q2
L, Q = "08", "q2"
E(L, Q, "wrong", "unchanged: short-way slerps flip", '''
def fixed_squad(q0, q1, a0, a1, t):
    return quatlib.slerp(quatlib.slerp(q0, q1, t), quatlib.slerp(a0, a1, t), 2 * t * (1 - t))
''')
E(L, Q, "wrong", "outer weight t instead of 2t(1-t) (does not return to q1 at t = 1)", '''
def fixed_squad(q0, q1, a0, a1, t):
    return quatlib.slerp(quatlib.slerp(q0, q1, t, shortest=False),
                         quatlib.slerp(a0, a1, t, shortest=False), t, shortest=False)
''')
E(L, Q, "wrong", "outer blend by normalised lerp instead of slerp", '''
def fixed_squad(q0, q1, a0, a1, t):
    p = quatlib.slerp(q0, q1, t, shortest=False)
    r = quatlib.slerp(a0, a1, t, shortest=False)
    h = 2 * t * (1 - t)
    m = (1 - h) * p + h * r
    return m / np.linalg.norm(m)
''')
E(L, Q, "wrong", "weight t(1-t) instead of 2t(1-t)", '''
def fixed_squad(q0, q1, a0, a1, t):
    return quatlib.slerp(quatlib.slerp(q0, q1, t, shortest=False),
                         quatlib.slerp(a0, a1, t, shortest=False), t * (1 - t), shortest=False)
''')
E(L, Q, "wrong", "calls quatlib.squad", '''
def fixed_squad(q0, q1, a0, a1, t):
    return quatlib.squad(q0, q1, a0, a1, t)
''')
E(L, Q, "wrong", "quatlib.squad through an alias", '''
from quatlib import squad as sq

def fixed_squad(q0, q1, a0, a1, t):
    return sq(q0, q1, a0, a1, t)
''')
E(L, Q, "wrong", "nlerp instead of slerp (no flip)", '''
def fixed_squad(q0, q1, a0, a1, t):
    return quatlib.nlerp(quatlib.nlerp(q0, q1, t, shortest=False),
                         quatlib.nlerp(a0, a1, t, shortest=False), 2 * t * (1 - t), shortest=False)
''')
E(L, Q, "wrong", "controls and keys swapped in the inner slerps", '''
def fixed_squad(q0, q1, a0, a1, t):
    return quatlib.slerp(quatlib.slerp(q0, a0, t, shortest=False),
                         quatlib.slerp(q1, a1, t, shortest=False), 2 * t * (1 - t), shortest=False)
''')
E(L, Q, "wrong", "flips a1 when a0.a1 < 0 (the bug by hand)", '''
def fixed_squad(q0, q1, a0, a1, t):
    if np.dot(a0, a1) < 0:
        a1 = -a1
    return quatlib.slerp(quatlib.slerp(q0, q1, t, shortest=False),
                         quatlib.slerp(a0, a1, t, shortest=False), 2 * t * (1 - t), shortest=False)
''')
E(L, Q, "right", "all three slerps with shortest=False", '''
def fixed_squad(q0, q1, a0, a1, t):
    return quatlib.slerp(quatlib.slerp(q0, q1, t, shortest=False),
                         quatlib.slerp(a0, a1, t, shortest=False), 2 * t * (1 - t), shortest=False)
''')
E(L, Q, "right", "negated result (sign does not matter), function name contains squad", '''
def fixed_squad(q0, q1, a0, a1, t):
    """No quatlib.squad here: slerps as written, no flips."""
    s = lambda a, b, u: quatlib.slerp(a, b, u, shortest=False)
    return -s(s(q0, q1, t), s(a0, a1, t), 2 * t * (1 - t))
''')
E(L, Q, "right", "own unflipped slerp via quatlib.power", '''
def _slerp_as_written(a, b, u):
    return quatlib.multiply(a, quatlib.power(quatlib.multiply(quatlib.conjugate(a), b), u))

def fixed_squad(q0, q1, a0, a1, t):
    return list(_slerp_as_written(_slerp_as_written(q0, q1, t), _slerp_as_written(a0, a1, t), 2 * t * (1 - t)))
''')

choice("08", "q3", "answer_q3", "b", [
    ('"a"', "confuses squad with piecewise slerp"),
    ('"A"', "same, upper case"),
    ('"c"', "thinks squad is C2"),
    ('"(c)"', "same, parentheses"),
    ('"d"', "thinks it passes through the controls, not the keys"),
    ('"bc"', "two letters"),
    ('"C1"', "the name instead of the letter"),
])

# ---------------------------------------------------------------- Lesson 09 q1 (40)
L, Q = "09", "q1"
for val, note in [("80", "doubles (quaternion half angle confusion)"), ("20", "halves"),
                  ("90", "multiplies 60 by 1.5"), ("np.radians(40)", "rad/s"),
                  ("60", "ignores the time"), ("0.025", "1.5 / 60"), ("120", "60 / 0.5"),
                  ("2400", "per minute")]:
    E(L, Q, "wrong", note, f"speed_q1 = {val}")
for val, note in [("40", "int"), ("40.0", "float"), ("60 / 1.5", "expression"),
                  ("np.float64(40)", "numpy scalar"), ("np.array(40.0)", "0-d array")]:
    E(L, Q, "right", note, f"speed_q1 = {val}")

choice("09", "q2", "answer_q2", "a", [
    ('"b"', "thinks nlerp's chord projects to another curve"),
    ('"B"', "same, upper case"),
    ('"c"', "thinks nlerp has constant speed too"),
    ('"(c)"', "same, parentheses"),
    ('"d"', "confuses with squad"),
    ('"ac"', "two letters"),
    ("0", "index instead of letter"),
])

# ---------------------------------------------------------------- Lesson 09 q3
L, Q = "09", "q3"
E(L, Q, "wrong", "no abs: sign flips give the long way round", '''
def angular_speed(path, times):
    d = np.sum(path[:-2] * path[2:], axis=1)
    return 2 * np.arccos(np.clip(d, -1, 1)) / (times[2:] - times[:-2])
''')
E(L, Q, "wrong", "divides by one time step", '''
def angular_speed(path, times):
    d = np.abs(np.sum(path[:-2] * path[2:], axis=1))
    return 2 * np.arccos(np.clip(d, -1, 1)) / (times[2:] - times[1:-1])
''')
E(L, Q, "wrong", "forward difference between i and i+1", '''
def angular_speed(path, times):
    d = np.abs(np.sum(path[1:-1] * path[2:], axis=1))
    return 2 * np.arccos(np.clip(d, -1, 1)) / (times[2:] - times[1:-1])
''')
E(L, Q, "wrong", "forgot the factor 2", '''
def angular_speed(path, times):
    d = np.abs(np.sum(path[:-2] * path[2:], axis=1))
    return np.arccos(np.clip(d, -1, 1)) / (times[2:] - times[:-2])
''')
E(L, Q, "wrong", "degrees per second", '''
def angular_speed(path, times):
    return np.degrees(quatlib.angle_between(path[:-2], path[2:])) / (times[2:] - times[:-2])
''')
E(L, Q, "wrong", "returns n values (pads the ends)", '''
def angular_speed(path, times):
    inner = quatlib.angle_between(path[:-2], path[2:]) / (times[2:] - times[:-2])
    return np.concatenate([[inner[0]], inner, [inner[-1]]])
''')
E(L, Q, "wrong", "off-by-one: loop over range(1, n - 2) misses the last interior sample", '''
def angular_speed(path, times):
    out = []
    for i in range(1, len(path) - 2):
        out.append(quatlib.angle_between(path[i - 1], path[i + 1]) / (times[i + 1] - times[i - 1]))
    return np.array(out)
''')
E(L, Q, "wrong", "uses matrix rows of dot products (path @ path.T) diagonal offset wrong", '''
def angular_speed(path, times):
    G = np.abs(path @ path.T)
    d = np.diagonal(G, offset=1)[:-1]
    return 2 * np.arccos(np.clip(d, -1, 1)) / (times[2:] - times[:-2])
''')
E(L, Q, "wrong", "forgot return", '''
def angular_speed(path, times):
    speeds = quatlib.angle_between(path[:-2], path[2:]) / (times[2:] - times[:-2])
''')
E(L, Q, "right", "vectorised with quatlib.angle_between", '''
def angular_speed(path, times):
    return quatlib.angle_between(path[:-2], path[2:]) / (times[2:] - times[:-2])
''')
E(L, Q, "right", "loop, list output", '''
def angular_speed(path, times):
    out = []
    for i in range(1, len(path) - 1):
        d = min(1.0, abs(float(np.dot(path[i - 1], path[i + 1]))))
        out.append(2 * np.arccos(d) / (times[i + 1] - times[i - 1]))
    return out
''')
E(L, Q, "right", "arctan2 of the relative quaternion", '''
def angular_speed(path, times):
    rel = quatlib.multiply(quatlib.conjugate(path[:-2]), path[2:])
    ang = 2 * np.arctan2(np.linalg.norm(rel[:, 1:], axis=1), np.abs(rel[:, 0]))
    return ang / (times[2:] - times[:-2])
''')
E(L, Q, "right", "align signs first, then the plain arccos", '''
def angular_speed(path, times):
    p = quatlib.align_signs(path)
    d = np.einsum("ij,ij->i", p[:-2], p[2:])
    return 2 * np.arccos(np.clip(np.abs(d), 0, 1)) / (times[2:] - times[:-2])
''')

# ---------------------------------------------------------------- Lesson 10 q1
L, Q = "10", "q1"
E(L, Q, "wrong", "short-way slerps (flips signs of the controls)", '''
def cubic_bezier(c0, c1, c2, c3, t):
    s = quatlib.slerp
    a, b, c = s(c0, c1, t), s(c1, c2, t), s(c2, c3, t)
    d, e = s(a, b, t), s(b, c, t)
    return s(d, e, t)
''')
E(L, Q, "wrong", "Bernstein blend of the components, normalised", '''
def cubic_bezier(c0, c1, c2, c3, t):
    m = (1 - t) ** 3 * c0 + 3 * (1 - t) ** 2 * t * c1 + 3 * (1 - t) * t ** 2 * c2 + t ** 3 * c3
    return m / np.linalg.norm(m)
''')
E(L, Q, "wrong", "uses 1 - t", '''
def cubic_bezier(c0, c1, c2, c3, t):
    s = lambda a, b, u: quatlib.slerp(a, b, u, shortest=False)
    u = 1 - t
    a, b, c = s(c0, c1, u), s(c1, c2, u), s(c2, c3, u)
    return s(s(a, b, u), s(b, c, u), u)
''')
E(L, Q, "wrong", "calls quatlib.splines.bezier", '''
def cubic_bezier(c0, c1, c2, c3, t):
    return quatlib.splines.bezier(np.array([c0, c1, c2, c3]), t)
''')
E(L, Q, "wrong", "bezier through an alias", '''
from quatlib.splines import bezier

def cubic_bezier(c0, c1, c2, c3, t):
    return bezier([c0, c1, c2, c3], t)
''')
E(L, Q, "wrong", "squad instead of the Bezier", '''
def cubic_bezier(c0, c1, c2, c3, t):
    return quatlib.squad(c0, c3, c1, c2, t)
''')
E(L, Q, "wrong", "stops after two levels (returns the left point)", '''
def cubic_bezier(c0, c1, c2, c3, t):
    s = lambda a, b, u: quatlib.slerp(a, b, u, shortest=False)
    a, b, c = s(c0, c1, t), s(c1, c2, t), s(c2, c3, t)
    return s(a, b, t)
''')
E(L, Q, "wrong", "skips a control: level one uses c0-c2 and c2-c3", '''
def cubic_bezier(c0, c1, c2, c3, t):
    s = lambda a, b, u: quatlib.slerp(a, b, u, shortest=False)
    a, b = s(c0, c1, t), s(c2, c3, t)
    return s(a, b, t)
''')
E(L, Q, "wrong", "forgot return", '''
def cubic_bezier(c0, c1, c2, c3, t):
    s = lambda a, b, u: quatlib.slerp(a, b, u, shortest=False)
    a, b, c = s(c0, c1, t), s(c1, c2, t), s(c2, c3, t)
    result = s(s(a, b, t), s(b, c, t), t)
''')
E(L, Q, "right", "De Casteljau with shortest=False", '''
def cubic_bezier(c0, c1, c2, c3, t):
    s = lambda a, b, u: quatlib.slerp(a, b, u, shortest=False)
    a, b, c = s(c0, c1, t), s(c1, c2, t), s(c2, c3, t)
    return s(s(a, b, t), s(b, c, t), t)
''')
E(L, Q, "right", "loop over levels, list output; docstring mentions quatlib.splines.bezier", '''
def cubic_bezier(c0, c1, c2, c3, t):
    """De Casteljau (not quatlib.splines.bezier)."""
    level = [c0, c1, c2, c3]
    while len(level) > 1:
        level = [quatlib.slerp(level[k], level[k + 1], t, shortest=False) for k in range(len(level) - 1)]
    return list(level[0])
''')
E(L, Q, "right", "own slerp helper named my_bezier_slerp", '''
def my_bezier_slerp(a, b, u):
    th = np.arccos(np.clip(np.dot(a, b), -1.0, 1.0))
    if th < 1e-12:
        return (1 - u) * a + u * b
    return (np.sin((1 - u) * th) * a + np.sin(u * th) * b) / np.sin(th)

def cubic_bezier(c0, c1, c2, c3, t):
    a, b, c = my_bezier_slerp(c0, c1, t), my_bezier_slerp(c1, c2, t), my_bezier_slerp(c2, c3, t)
    return my_bezier_slerp(my_bezier_slerp(a, b, t), my_bezier_slerp(b, c, t), t)
''')

# ---------------------------------------------------------------- Lesson 10 q2
L, Q = "10", "q2"
E(L, Q, "wrong", "plain average (ignores durations)", '''
def tangent(r_before, r_after, d_before, d_after):
    return (r_before + r_after) / 2
''')
E(L, Q, "wrong", "weights by each segment's own duration", '''
def tangent(r_before, r_after, d_before, d_after):
    return (d_before * r_before + d_after * r_after) / (d_before + d_after)
''')
E(L, Q, "wrong", "forgot to divide by the total duration", '''
def tangent(r_before, r_after, d_before, d_after):
    return d_after * r_before + d_before * r_after
''')
E(L, Q, "wrong", "sum of the rates", '''
def tangent(r_before, r_after, d_before, d_after):
    return r_before + r_after
''')
E(L, Q, "wrong", "divides by 2 instead of the total duration", '''
def tangent(r_before, r_after, d_before, d_after):
    return (d_after * r_before + d_before * r_after) / 2
''')
E(L, Q, "wrong", "rate times duration (chord rotation vectors) averaged", '''
def tangent(r_before, r_after, d_before, d_after):
    return (r_before * d_before + r_after * d_after) / 2
''')
E(L, Q, "right", "harmonic form: weights 1/duration on rate/duration (algebraically the same)", '''
def tangent(r_before, r_after, d_before, d_after):
    return (r_before / d_before + r_after / d_after) / (1 / d_before + 1 / d_after)
''')
E(L, Q, "wrong", "returns only the after rate", '''
def tangent(r_before, r_after, d_before, d_after):
    return r_after
''')
E(L, Q, "wrong", "forgot return", '''
def tangent(r_before, r_after, d_before, d_after):
    w = (d_after * r_before + d_before * r_after) / (d_before + d_after)
''')
E(L, Q, "right", "weighted by the other segment's duration", '''
def tangent(r_before, r_after, d_before, d_after):
    return (d_after * r_before + d_before * r_after) / (d_before + d_after)
''')
E(L, Q, "right", "np.average with weights, list output", '''
def tangent(r_before, r_after, d_before, d_after):
    return list(np.average([r_before, r_after], axis=0, weights=[d_after, d_before]))
''')
E(L, Q, "right", "as a lerp of the two rates", '''
def tangent(r_before, r_after, d_before, d_after):
    f = d_before / (d_before + d_after)
    return tuple(np.asarray(r_before) + f * (np.asarray(r_after) - np.asarray(r_before)))
''')

choice("10", "q3", "answer_q3", "d", [
    ('"a"', "thinks piecewise slerp is smooth"),
    ('"b"', "thinks squad is C2"),
    ('"B"', "same, upper case"),
    ('"c"', "thinks Catmull-Rom is C2 (it is C1)"),
    ('"(c)"', "same, parentheses"),
    ('"cd"', "two letters"),
    ('"RotationSpline"', "the name instead of the letter"),
])

# ---------------------------------------------------------------- Lesson 11 q1
L, Q = "11", "q1"
E(L, Q, "wrong", "uses the camera's matrix itself", '''
def view_rotation(q):
    return quatlib.to_matrix(q)
''')
E(L, Q, "wrong", "matrix of -q (same matrix, not the inverse)", '''
def view_rotation(q):
    return quatlib.to_matrix(-q)
''')
E(L, Q, "wrong", "negated matrix", '''
def view_rotation(q):
    return -quatlib.to_matrix(q)
''')
E(L, Q, "wrong", "inverse and transpose both (back to M)", '''
def view_rotation(q):
    return np.linalg.inv(quatlib.to_matrix(q)).T
''')
E(L, Q, "wrong", "conjugate then transpose (back to M)", '''
def view_rotation(q):
    return quatlib.to_matrix(quatlib.conjugate(q)).T
''')
E(L, Q, "wrong", "returns the 4x4 view matrix with zero eye", '''
def view_rotation(q):
    V = np.eye(4)
    V[:3, :3] = quatlib.to_matrix(q).T
    return V
''')
E(L, Q, "wrong", "returns the inverse quaternion, not a matrix", '''
def view_rotation(q):
    return quatlib.inverse(q)
''')
E(L, Q, "wrong", "forgot return", '''
def view_rotation(q):
    M = quatlib.to_matrix(q).T
''')
E(L, Q, "wrong", "elementwise reciprocal as 'inverse'", '''
def view_rotation(q):
    with np.errstate(divide="ignore"):
        return 1.0 / quatlib.to_matrix(q)
''')
E(L, Q, "right", "transpose", '''
def view_rotation(q):
    return quatlib.to_matrix(q).T
''')
E(L, Q, "right", "np.linalg.inv", '''
def view_rotation(q):
    return np.linalg.inv(quatlib.to_matrix(q))
''')
E(L, Q, "right", "matrix of the conjugate, nested list", '''
def view_rotation(q):
    return quatlib.to_matrix(quatlib.conjugate(q)).tolist()
''')
E(L, Q, "right", "rows are rotated basis vectors (M^T by construction)", '''
def view_rotation(q):
    return np.array([quatlib.rotate(q, e) for e in np.eye(3)])
''')

# ---------------------------------------------------------------- Lesson 11 q2
L, Q = "11", "q2"
E(L, Q, "wrong", "row instead of column of eigh", '''
def average(qs):
    M = qs.T @ qs
    vals, vecs = np.linalg.eigh(M)
    return vecs[-1]
''')
E(L, Q, "wrong", "eigenvector of the smallest eigenvalue (eigh sorts ascending)", '''
def average(qs):
    M = qs.T @ qs
    vals, vecs = np.linalg.eigh(M)
    return vecs[:, 0]
''')
E(L, Q, "wrong", "component average, normalised (fails with mixed signs)", '''
def average(qs):
    m = np.mean(qs, axis=0)
    return m / np.linalg.norm(m)
''')
E(L, Q, "wrong", "calls quatlib.mean", '''
def average(qs):
    return quatlib.mean(qs)
''')
E(L, Q, "wrong", "quatlib.mean via alias", '''
from quatlib import mean as qmean

def average(qs):
    return qmean(qs)
''')
E(L, Q, "wrong", "M = q q^T over samples (n x n), returns n numbers", '''
def average(qs):
    M = qs @ qs.T
    vals, vecs = np.linalg.eigh(M)
    return vecs[:, -1]
''')
E(L, Q, "wrong", "returns all eigenvectors (4x4)", '''
def average(qs):
    vals, vecs = np.linalg.eigh(qs.T @ qs)
    return vecs
''')
E(L, Q, "wrong", "returns the largest eigenvalue", '''
def average(qs):
    vals, vecs = np.linalg.eigh(qs.T @ qs)
    return vals[-1]
''')
E(L, Q, "wrong", "forgot return", '''
def average(qs):
    vals, vecs = np.linalg.eigh(qs.T @ qs)
    q = vecs[:, -1]
''')
E(L, Q, "wrong", "canonicalises each, then averages components", '''
def average(qs):
    c = np.array([quatlib.canonical(q) for q in qs])
    m = c.mean(axis=0)
    return m / np.linalg.norm(m)
''')
E(L, Q, "right", "last column of eigh", '''
def average(qs):
    M = qs.T @ qs
    vals, vecs = np.linalg.eigh(M)
    return vecs[:, -1]
''')
E(L, Q, "right", "sum of outer products, argmax, negated, list", '''
def average(qs):
    M = sum(np.outer(q, q) for q in qs)
    vals, vecs = np.linalg.eigh(M)
    return list(-vecs[:, np.argmax(vals)])
''')
E(L, Q, "right", "einsum, canonical; docstring mentions quatlib.mean", '''
def average(qs):
    """Markley's method, as in quatlib.mean."""
    M = np.einsum("ni,nj->ij", qs, qs) / len(qs)
    w, V = np.linalg.eigh(M)
    return tuple(quatlib.canonical(V[:, 3]))
''')

# ---------------------------------------------------------------- Lesson 11 q3 (120)
L, Q = "11", "q3"
for val, note in [("60", "thinks the object turns as far as the drag"), ("30", "half angle"),
                  ("240", "four times"), ("np.radians(120)", "radians"), ("180", "guesses a half turn"),
                  ("90", "quarter turn"), ("360", "full turn (drag across the whole ball)")]:
    E(L, Q, "wrong", note, f"angle_q3 = {val}")
for val, note in [("120", "int"), ("120.0", "float"), ("2 * 60", "expression"),
                  ("np.float64(120)", "numpy scalar")]:
    E(L, Q, "right", note, f"angle_q3 = {val}")

# ---------------------------------------------------------------- extra entries (shapes, strings, errors)
E("00", "q1", "wrong", "4x1 column instead of 4 numbers", '''
def axis_angle_quaternion(axis, degrees):
    theta = np.radians(degrees)
    a = axis / np.linalg.norm(axis)
    return np.concatenate([[np.cos(theta / 2)], a * np.sin(theta / 2)]).reshape(4, 1)
''')
E("00", "q1", "wrong", "integer division in the half angle (degrees // 2)", '''
def axis_angle_quaternion(axis, degrees):
    half = np.radians(degrees // 2)
    a = axis / np.linalg.norm(axis)
    return np.concatenate([[np.cos(half)], a * np.sin(half)])
''')
E("00", "q2", "wrong", "a string instead of numbers", 'turned = "(0, 1, 0)"')
E("09", "q1", "wrong", "a string instead of a number", 'speed_q1 = "40"')
E("11", "q3", "wrong", "a string with the unit", 'angle_q3 = "120 degrees"')
E("03", "q1", "wrong", "exception inside: indexes v[3] (off by one)", '''
def rotate_vector(q, v):
    p = np.array([0.0, v[1], v[2], v[3]])
    return quatlib.multiply(quatlib.multiply(q, p), quatlib.conjugate(q))[1:]
''')
E("11", "q2", "wrong", "exception inside: vecs[:, 4] (off by one)", '''
def average(qs):
    vals, vecs = np.linalg.eigh(qs.T @ qs)
    return vecs[:, 4]
''')
E("10", "q2", "wrong", "integer division", '''
def tangent(r_before, r_after, d_before, d_after):
    return (d_after * r_before + d_before * r_after) // (d_before + d_after)
''')
E("05", "q1", "wrong", "only handles a.b >= 0 (returns nothing otherwise)", '''
def rotation_angle_between(p, q):
    d = np.dot(p, q)
    if d >= 0:
        return 2 * np.arccos(min(d, 1.0))
''')
E("11", "q3", "right", "0-d numpy array", "angle_q3 = np.array(120.0)")
E("05", "q2", "right", "0-d numpy array", "angle_q2 = np.array(73.74)")
E("01", "q2", "right", "0-d numpy array, roll + 720", "roll_q2 = np.array(690.0)")
E("07", "q3", "right", "numpy column flattened by the student", "omega_q3 = np.array([[0.0], [0.0], [2.0]]).ravel()")
