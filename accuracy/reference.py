"""Exact (50-digit mpmath) rotation maths for the accuracy report.

Conventions are RotLab's (../shared/api.md): quaternions (w, x, y, z),
Hamilton product, rotating p by q p q*; matrices as lists of rows; intrinsic
"XYZ" [a, b, c] is Rx(a) Ry(b) Rz(c), extrinsic "xyz" [a, b, c] is
Rz(c) Ry(b) Rx(a).
"""
from mpmath import mp, mpf

mp.dps = 50

AXIS = {"X": 0, "Y": 1, "Z": 2}


def m(x):
    """A double (or anything mpmath takes) as an exact mpf."""
    return mpf(x)


def qmul(a, b):
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (
        aw * bw - ax * bx - ay * by - az * bz,
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
    )


def norm(v):
    return mp.sqrt(sum(c * c for c in v))


def normalize(v):
    n = norm(v)
    return tuple(c / n for c in v)


def elementary(axis, angle):
    v = [mpf(0)] * 3
    v[axis] = mp.sin(angle / 2)
    return (mp.cos(angle / 2), v[0], v[1], v[2])


def intrinsic(seq, angles):
    """The axes and angles in the order they apply in the object's frame."""
    axes = [AXIS[c.upper()] for c in seq]
    angles = list(angles)
    if seq.islower():
        axes, angles = axes[::-1], angles[::-1]
    return axes, angles


def quat_from_euler(seq, angles):
    axes, a = intrinsic(seq, [m(x) for x in angles])
    return qmul(qmul(elementary(axes[0], a[0]), elementary(axes[1], a[1])), elementary(axes[2], a[2]))


def matrix_from_quat(q):
    w, x, y, z = normalize(q)
    return [
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ]


def quat_from_rotation(r):
    """Shepperd's method on an exactly orthogonal matrix (any branch is
    exact at 50 digits; the largest keeps it well away from 0/0)."""
    t = r[0][0] + r[1][1] + r[2][2]
    k = max(range(4), key=lambda i: t if i == 3 else r[i][i])
    if k == 3:
        w = mp.sqrt(1 + t) / 2
        q = (w, (r[2][1] - r[1][2]) / (4 * w), (r[0][2] - r[2][0]) / (4 * w), (r[1][0] - r[0][1]) / (4 * w))
    else:
        i, j, l = k, (k + 1) % 3, (k + 2) % 3
        s = mp.sqrt(1 + r[i][i] - r[j][j] - r[l][l]) / 2
        v = [mpf(0)] * 3
        v[i] = s
        v[j] = (r[j][i] + r[i][j]) / (4 * s)
        v[l] = (r[l][i] + r[i][l]) / (4 * s)
        q = ((r[l][j] - r[j][l]) / (4 * s), v[0], v[1], v[2])
    return normalize(q)


def _inverse_transpose(a):
    c = [[a[(i + 1) % 3][(j + 1) % 3] * a[(i + 2) % 3][(j + 2) % 3] - a[(i + 1) % 3][(j + 2) % 3] * a[(i + 2) % 3][(j + 1) % 3] for j in range(3)] for i in range(3)]
    det = sum(a[0][j] * c[0][j] for j in range(3))
    return [[c[i][j] / det for j in range(3)] for i in range(3)]  # cofactor / det = inverse transpose


def nearest_rotation(rows):
    """The rotation nearest to a (nearly orthogonal) matrix in the Frobenius
    norm: its polar factor, by Newton's iteration X <- (X + X^-T) / 2, which
    converges quadratically from an orthogonality error of 1e-16."""
    x = [[m(v) for v in r] for r in rows]
    for _ in range(8):
        y = _inverse_transpose(x)
        nx = [[(x[i][j] + y[i][j]) / 2 for j in range(3)] for i in range(3)]
        d = max(abs(nx[i][j] - x[i][j]) for i in range(3) for j in range(3))
        x = nx
        if d < mpf(10) ** (-45):
            break
    return x


def quat_from_matrix(rows):
    return quat_from_rotation(nearest_rotation(rows))


def canonical(q):
    return tuple(-c for c in q) if q[0] < 0 else q


def axis_angle_from_quat(q):
    w, x, y, z = canonical(normalize(q))
    s = norm((x, y, z))
    if s == 0:
        return (mpf(1), mpf(0), mpf(0)), mpf(0)
    return (x / s, y / s, z / s), 2 * mp.atan2(s, w)


def quat_from_axis_angle(axis, angle):
    u = normalize([m(c) for c in axis])
    h = m(angle) / 2
    s = mp.sin(h)
    return (mp.cos(h), s * u[0], s * u[1], s * u[2])


def quat_from_rotvec(v):
    v = [m(c) for c in v]
    t = norm(v)
    if t == 0:
        return (mpf(1), mpf(0), mpf(0), mpf(0))
    return quat_from_axis_angle(v, t)


def slerp(q0, q1, t, shortest=True):
    a = normalize([m(c) for c in q0])
    b = normalize([m(c) for c in q1])
    if shortest and sum(x * y for x, y in zip(a, b)) < 0:
        b = tuple(-c for c in b)
    omega = 2 * mp.atan2(norm([x - y for x, y in zip(a, b)]), norm([x + y for x, y in zip(a, b)]))
    if omega == 0:
        return a
    t = m(t)
    s = mp.sin(omega)
    ka, kb = mp.sin((1 - t) * omega) / s, mp.sin(t * omega) / s
    return tuple(ka * x + kb * y for x, y in zip(a, b))


def rotate(q, v):
    r = matrix_from_quat([m(c) for c in q])
    v = [m(c) for c in v]
    return [sum(r[i][j] * v[j] for j in range(3)) for i in range(3)]


# ---- distances --------------------------------------------------------------

def quat_error(out, ref):
    """|out - ref| modulo the sign of the quaternion (ref is a unit quaternion)."""
    o = [m(c) for c in out]
    return min(norm([a - b for a, b in zip(o, ref)]), norm([a + b for a, b in zip(o, ref)]))


def matrix_error(out, ref):
    """Frobenius norm of the difference; out is 9 numbers row-major."""
    return mp.sqrt(sum((m(out[3 * i + j]) - ref[i][j]) ** 2 for i in range(3) for j in range(3)))


def rotation_distance(qa, qb):
    """The angle of the rotation between two unit quaternions (sign-free)."""
    d = norm([a - b for a, b in zip(qa, qb)])
    s = norm([a + b for a, b in zip(qa, qb)])
    return 2 * mp.atan2(min(d, s), max(d, s))
