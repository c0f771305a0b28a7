#!/usr/bin/env python3
"""Constants of the pose layer's rotation-vector formulation (docs/math/pose.md §4-5).

Run with Debian's interpreter (python3-sympy, python3-numpy):
    /usr/bin/python3 docs/derivations/so3_bounds.py
It prints the constants of include/softmotion/pose/so3_bounds.hpp and checks them.

Notation: r = theta*u the rotation vector, K = [r]x, s = theta^2,
  J(r) = I + a(s) K + b(s) K^2                       (left Jacobian of SO(3))
  a = (1 - cos theta)/theta^2,  b = (theta - sin theta)/theta^3,
  a_s, b_s, a_ss, b_ss their first and second derivatives with respect to s.
Angular velocity, acceleration and jerk of Q(t) = exp(r(t)) in the fixed frame:
  w    = J r'
  alpha = J r'' + H[r', r']                           H[x, v] = dJ/dt(r, r'=x) v
  zeta = J r''' + H[r'', r'] + 2 H[r', r''] + C[r']  C[x] = d^2J/dt^2 x with r'' = 0
Bounds used by the planner (valid for every r, not only |r| <= pi):
  |w| <= |r'|                       (the singular values of J are 1 and sinc(theta/2) <= 1)
  |H[x, x]|            <= c1 |x|^2
  |H[y, x] + 2 H[x, y]| <= c2 |x| |y|
  |C[x]|               <= c3 |x|^3
c1, c2, c3 are suprema over theta in [0, inf) and over directions; near the anchor
the planner uses the sharper c1(θ) <= kS1 θ, c2(θ) <= 1/2 + kS2 θ, c3(θ) <= kS3 θ
(θ = |r|), whose slopes the script also evaluates. The script
evaluates them on a grid theta in (0, 60] (directions exactly, by symmetry about
u and a singular value decomposition), shows with closed-form tail bounds that
every function stays below its grid supremum for theta > 60, and adds a margin
for the grid spacing.
"""
import numpy as np
from sympy import symbols, cos, sin, diff, simplify, series, Rational, factorial, lambdify

t = symbols('theta', positive=True)
A = (1 - cos(t)) / t**2
B = (t - sin(t)) / t**3
d_s = lambda f: simplify(diff(f, t) / (2 * t))
A_s, B_s = d_s(A), d_s(B)
A_ss, B_ss = d_s(A_s), d_s(B_s)
E = 1 / t**2 - (1 + cos(t)) / (2 * t * sin(t))  # J^-1 = I - K/2 + e K^2

print("closed forms (used for theta^2 >= 4; inverse coefficient e for theta^2 >= 1):")
for name, f in [("a_s", A_s), ("b_s", B_s), ("a_ss", A_ss), ("b_ss", B_ss)]:
    print(f"  {name} = {f}")

# Series in s = theta^2: a = sum (-1)^k s^k/(2k+2)!, b = sum (-1)^k s^k/(2k+3)!.
def series_coeffs(offset, derivative, terms):
    out = []
    for k in range(derivative, derivative + terms):
        c = Rational((-1)**k, factorial(2 * k + offset))
        for m in range(derivative):
            c *= (k - m)
        out.append(c)
    return out

for name, f, off, der in [("a", A, 2, 0), ("b", B, 3, 0), ("a_s", A_s, 2, 1), ("b_s", B_s, 3, 1),
                          ("a_ss", A_ss, 2, 2), ("b_ss", B_ss, 3, 2)]:
    cs = series_coeffs(off, der, 6)
    ser = series(f, t, 0, 12).removeO()
    for i, c in enumerate(cs):
        assert simplify(ser.coeff(t, 2 * i) - c) == 0, (name, i)
print("series in s checked against sympy for a, b and their s-derivatives")
print("series of e:", series(E, t, 0, 14))

f = {n: lambdify(t, g, "numpy") for n, g in
     [("a", A), ("b", B), ("a_s", A_s), ("b_s", B_s), ("a_ss", A_ss), ("b_ss", B_ss)]}

def cross(x, y):
    return np.cross(x, y)

def H(th, x, v):
    """dJ/dt (r = (th,0,0), r' = x) applied to v."""
    r = np.array([th, 0.0, 0.0])
    sd = 2 * r @ x
    return (f["a_s"](th) * sd * cross(r, v) + f["a"](th) * cross(x, v) + f["b_s"](th) * sd * cross(r, cross(r, v))
            + f["b"](th) * (cross(x, cross(r, v)) + cross(r, cross(x, v))))

def C(th, x):
    r = np.array([th, 0.0, 0.0])
    sd, n2 = 2 * r @ x, x @ x
    return ((f["a_ss"](th) * sd**2 + 2 * f["a_s"](th) * n2) * cross(r, x)
            + (f["b_ss"](th) * sd**2 + 2 * f["b_s"](th) * n2) * cross(r, cross(r, x))
            + 2 * f["b_s"](th) * sd * cross(x, cross(r, x)))

# --- check H and C against finite differences of w(t) = J(r(t)) r'(t) ------------------
def expm(r):
    th = np.linalg.norm(r)
    K = np.array([[0, -r[2], r[1]], [r[2], 0, -r[0]], [-r[1], r[0], 0]])
    return np.eye(3) + np.sin(th) / th * K + (1 - np.cos(th)) / th**2 * K @ K

def omega_fd(rf, t0, h=1e-5):
    dR = (expm(rf(t0 + h)) - expm(rf(t0 - h))) / (2 * h)
    W = dR @ expm(rf(t0)).T
    return np.array([W[2, 1], W[0, 2], W[1, 0]])

def frame(r):
    """Rows: an orthonormal basis whose first vector is r/|r| (H and C are equivariant)."""
    u = r / np.linalg.norm(r)
    w = np.cross(u, [1, 0, 0]) if abs(u[0]) < 0.9 else np.cross(u, [0, 1, 0])
    w /= np.linalg.norm(w)
    return np.array([u, w, np.cross(u, w)])

def kinematics(r, x, y, z):
    """w, alpha, zeta from the formulas, in the fixed frame."""
    Q = frame(r); th = np.linalg.norm(r)
    K = np.array([[0, 0, 0], [0, 0, -th], [0, th, 0]])
    Jm = np.eye(3) + f["a"](th) * K + f["b"](th) * K @ K
    x, y, z = Q @ x, Q @ y, Q @ z
    w = Jm @ x
    alpha = Jm @ y + H(th, x, x)
    zeta = Jm @ z + H(th, y, x) + 2 * H(th, x, y) + C(th, x)
    return Q.T @ w, Q.T @ alpha, Q.T @ zeta

rng = np.random.default_rng(1)
for _ in range(50):
    p0, p1, p2, p3 = (rng.normal(size=3) * rng.uniform(0.1, 2.0) for _ in range(4))
    rf = lambda s: p0 + p1 * s + p2 * s**2 / 2 + p3 * s**3 / 6
    drf = lambda s: p1 + p2 * s + p3 * s**2 / 2
    ddrf = lambda s: p2 + p3 * s
    k = lambda s: kinematics(rf(s), drf(s), ddrf(s), p3)
    h = 1e-5
    w0, alpha0, zeta0 = k(0.0)
    assert np.allclose(w0, omega_fd(rf, 0.0), atol=1e-8), (w0, omega_fd(rf, 0.0))
    assert np.allclose(alpha0, (k(h)[0] - k(-h)[0]) / (2 * h), atol=1e-7)
    assert np.allclose(zeta0, (k(h)[1] - k(-h)[1]) / (2 * h), atol=1e-7)
print("w, alpha, zeta formulas checked against finite differences of exp(r(t))")

# --- suprema on the grid ----------------------------------------------------------------
def H_many(th, X, V):
    """H for arrays of directions X, V (shape (n, 3)), r = (th, 0, 0)."""
    r = np.array([th, 0.0, 0.0])
    sd = 2 * X @ r
    cr = lambda p, q: np.cross(p, q)
    rb = np.broadcast_to(r, X.shape)
    return (f["a_s"](th) * sd[:, None] * cr(rb, V) + f["a"](th) * cr(X, V)
            + f["b_s"](th) * sd[:, None] * cr(rb, cr(rb, V)) + f["b"](th) * (cr(X, cr(rb, V)) + cr(rb, cr(X, V))))

def C_many(th, X):
    r = np.array([th, 0.0, 0.0])
    rb = np.broadcast_to(r, X.shape)
    sd, n2 = 2 * X @ r, np.einsum("ij,ij->i", X, X)
    cr = lambda p, q: np.cross(p, q)
    return (((f["a_ss"](th) * sd**2 + 2 * f["a_s"](th) * n2))[:, None] * cr(rb, X)
            + ((f["b_ss"](th) * sd**2 + 2 * f["b_s"](th) * n2))[:, None] * cr(rb, cr(rb, X))
            + (2 * f["b_s"](th) * sd)[:, None] * cr(X, cr(rb, X)))

thetas = np.concatenate([np.arange(0.0005, 0.05, 0.0005), np.arange(0.05, 60.0 + 1e-9, 0.005)])
phis = np.linspace(0.0, np.pi, 721)
X = np.column_stack([np.cos(phis), np.sin(phis), np.zeros_like(phis)])
c1 = c2 = c3 = 0.0
arg1 = arg2 = arg3 = 0.0
k1 = k2 = k3 = 0.0  # slopes: c1(θ) <= k1 θ, c2(θ) <= 1/2 + k2 θ, c3(θ) <= k3 θ
for th in thetas:
    v1 = np.linalg.norm(H_many(th, X, X), axis=1).max()
    cols = [H_many(th, np.broadcast_to(e, X.shape), X) + 2 * H_many(th, X, np.broadcast_to(e, X.shape))
            for e in np.eye(3)]
    M = np.stack(cols, axis=2)  # (n, 3, 3): column k is the map applied to e_k
    v2 = np.linalg.svd(M, compute_uv=False)[:, 0].max()
    v3 = np.linalg.norm(C_many(th, X), axis=1).max()
    k1, k2, k3 = max(k1, v1 / th), max(k2, (v2 - 0.5) / th), max(k3, v3 / th)
    if v1 > c1: c1, arg1 = v1, th
    if v2 > c2: c2, arg2 = v2, th
    if v3 > c3: c3, arg3 = v3, th
print(f"slopes near the anchor: c1(θ) <= {k1:.6f} θ, c2(θ) <= 1/2 + {k2:.6f} θ, c3(θ) <= {k3:.6f} θ")
print(f"grid suprema: c1 = {c1:.6f} (theta {arg1:.3f}; 1/pi = {1/np.pi:.6f}), "
      f"c2 = {c2:.6f} (theta {arg2:.3f}), c3 = {c3:.6f} (theta {arg3:.3f})")

# --- tails: triangle-inequality bounds with |1-cos| <= 2, |sin| <= 1, for theta >= 60 -------
# |a| <= 2/th^2, |b| <= (th+1)/th^3, |a_s| <= (th/2+2)/th^4, |b_s| <= (3th+3)/(2 th^5),
# |a_ss| <= (th^2+5th+16)/(4 th^6), |b_ss| <= (th^2+15th+23)/(4 th^7);
# with |r.x| <= th, |r x x| <= th, ...:
tail1 = lambda th: 2 * (th / 2 + 2) / th**2 + 2 * (3 * th + 3) / (2 * th**2) + (th + 1) / th**2
tail2 = lambda th: 2 / th**2 + 6 * (th / 2 + 2) / th**2 + 6 * (3 * th + 3) / (2 * th**2) + 4 * (th + 1) / th**2
tail3 = lambda th: (4 * (th**2 + 5 * th + 16) / (4 * th**3) + 2 * (th / 2 + 2) / th**3 * th
                    + 4 * (th**2 + 15 * th + 23) / (4 * th**3) + 6 * (3 * th + 3) / (2 * th**3))
for th in [60.0, 100.0, 1e3, 1e6]:
    assert tail1(th) < c1 and tail2(th) < c2 and tail3(th) < c3, th
for g, name in [(lambda th: abs(f["a"](th)) - 2 / th**2, "a"), (lambda th: abs(f["a_s"](th)) - (th / 2 + 2) / th**4, "a_s"),
                (lambda th: abs(f["b_s"](th)) - (3 * th + 3) / (2 * th**5), "b_s"),
                (lambda th: abs(f["a_ss"](th)) - (th**2 + 5 * th + 16) / (4 * th**6), "a_ss"),
                (lambda th: abs(f["b_ss"](th)) - (th**2 + 15 * th + 23) / (4 * th**7), "b_ss")]:
    assert max(g(th) for th in np.linspace(60, 200, 2001)) <= 0, name
print("tail bounds for theta >= 60 are below the grid suprema (and decrease like 1/theta)")

# Margin: the functions have |d/dtheta| < 2 on the grid, so a grid step of 0.005
# misses at most 0.005 (x2 for the direction grid); the constants add more.
print(f"constants: kC1 = 0.3184 (>= {c1:.5f}), kC2 = 0.99 (>= {c2:.5f}), kC3 = 0.166 (>= {c3:.5f})")
assert 0.3184 >= c1 + 1e-5 and 0.99 >= c2 + 0.01 and 0.166 >= c3 + 0.0015
# Near the anchor (small θ) the terms vanish like θ (c2 tends to 1/2: ζ = r⃛ + ½ ṙ×r̈ at r = 0);
# the slopes are largest as θ -> 0 (k1 -> b(0) = 1/6), where the grid is finest.
print(f"slopes: kS1 = 0.16668 (>= {k1:.6f}), kS2 = 0.1985 (>= {k2:.6f}), kS3 = 0.0862 (>= {k3:.6f})")
assert 0.16668 >= k1 and 0.1985 >= k2 * 1.005 and 0.0862 >= k3 * 1.005
