"""NumPy/SciPy peer: hand-written banded Newmark (average acceleration) on Hermite
elements, effective matrix Cholesky-factored once (scipy.linalg.cholesky_banded), each step
two banded triangular solves (cho_solve_banded) and banded products, in two forms: for the
displacement (`run`, the classic effective-stiffness form) and for the acceleration
(`run_acceleration_form`, as boomdyn). Prints the solve times, or the tip history."""
import sys, time
import numpy as np
from scipy.linalg import cholesky_banded, cho_solve_banded
from common import *


def element(h):
    ei, m = E * I, RHO * AREA
    k = ei / h**3 * np.array([[12, 6*h, -12, 6*h], [6*h, 4*h*h, -6*h, 2*h*h],
                              [-12, -6*h, 12, -6*h], [6*h, 2*h*h, -6*h, 4*h*h]])
    mm = m * h / 420 * np.array([[156, 22*h, 54, -13*h], [22*h, 4*h*h, 13*h, -3*h*h],
                                 [54, 13*h, 156, -22*h], [-13*h, -3*h*h, -22*h, 4*h*h]])
    return k, mm


def to_upper_banded(a, u):
    n = a.shape[0]
    ab = np.zeros((u + 1, n))
    for d in range(u + 1):
        ab[u - d, d:] = np.diagonal(a, d)
    return ab


def banded_matvec(ab, u, x):
    n = x.size
    y = ab[u] * x
    for d in range(1, u + 1):
        y[:-d] += ab[u - d, d:] * x[d:]
        y[d:] += ab[u - d, d:] * x[:-d]
    return y


def run(n_el, record=None, start='first-step'):
    """Timed displacement form; `record` gets the tip at steps 1..5000; the initial
    acceleration is from equilibrium, a_0 = -r s_0 (common.py)."""
    h = LENGTH / n_el
    n = 2 * n_el
    k_e, m_e = element(h)
    K = np.zeros((n + 2, n + 2)); M = np.zeros((n + 2, n + 2))
    for e in range(n_el):
        s = slice(2 * e, 2 * e + 4)
        K[s, s] += k_e; M[s, s] += m_e
    K, M = K[2:, 2:], M[2:, 2:]  # clamp the root
    alpha, beta = rayleigh()
    C = alpha * M + beta * K
    u = 3
    r = np.zeros(n); r[0::2] = 1.0
    mr = M @ r
    a0, a1 = 4 / DT**2, 2 / DT
    keff = cholesky_banded(to_upper_banded(K + a0 * M + a1 * C, u))
    mb, cb, kb = (to_upper_banded(x, u) for x in (M, C, K))
    x = np.zeros(n); v = np.zeros(n); a = -r * input_at(0, start)
    t0 = time.perf_counter()
    for step in range(STEPS):
        f = -mr * input_at(step + 1, start)
        rhs = f + banded_matvec(mb, u, a0 * x + 4 / DT * v + a) + banded_matvec(cb, u, a1 * x + v)
        x_new = cho_solve_banded((keff, False), rhs)
        a_new = a0 * (x_new - x) - 4 / DT * v - a
        v = v + DT / 2 * (a + a_new)
        x, a = x_new, a_new
        if record is not None:
            record.append(x[-2])
    t1 = time.perf_counter()
    return t1 - t0, x[-2]


def run_acceleration_form(n_el, start='first-step', record=None):
    """The same scheme solved for the acceleration (as boomdyn does): S a_new = f - C v_p -
    K u_p, S = M + dt/2 C + dt^2/4 K, Cholesky-factored once, banded products. Free of the
    displacement form's cancellation a_new = 4 (x_new - x) / dt^2 - ... Returns (solve time
    in s, final tip); `record` gets the tip at steps 1..5000."""
    h = LENGTH / n_el
    n = 2 * n_el
    k_e, m_e = element(h)
    K = np.zeros((n + 2, n + 2)); M = np.zeros((n + 2, n + 2))
    for e in range(n_el):
        s = slice(2 * e, 2 * e + 4)
        K[s, s] += k_e; M[s, s] += m_e
    K, M = K[2:, 2:], M[2:, 2:]
    alpha, beta = rayleigh()
    C = alpha * M + beta * K
    u = 3
    r = np.zeros(n); r[0::2] = 1.0
    mr = M @ r
    S = cholesky_banded(to_upper_banded(M + DT / 2 * C + DT * DT / 4 * K, u))
    cb, kb = (to_upper_banded(x, u) for x in (C, K))
    x = np.zeros(n); v = np.zeros(n); a = -r * input_at(0, start)
    t0 = time.perf_counter()
    for step in range(STEPS):
        f = -mr * input_at(step + 1, start)
        up = x + DT * v + DT * DT / 4 * a
        vp = v + DT / 2 * a
        a = cho_solve_banded((S, False), f - banded_matvec(cb, u, vp) - banded_matvec(kb, u, up))
        x = up + DT * DT / 4 * a
        v = vp + DT / 2 * a
        if record is not None:
            record.append(x[-2])
    t1 = time.perf_counter()
    return t1 - t0, x[-2]


if __name__ == '__main__':
    if sys.argv[1:2] == ['tips-acceleration-form']:
        for n in [int(a) for a in sys.argv[2:]] or [40, 400]:
            tips = []
            run_acceleration_form(n, record=tips)
            print(f'numpy_acceleration_form elements={n} tip_100={tips[99]!r} '
                  f'tip_500={tips[499]!r} tip_1000={tips[999]!r} tip_5000={tips[4999]!r} '
                  f'peak={max(tips, key=abs)!r}')
        sys.exit(0)
    if sys.argv[1:2] == ['tips']:  # tip w(L) at steps 100, 500, 1000, 5000 and the peak
        for n in [int(a) for a in sys.argv[2:]] or [40, 400]:
            tips = []
            run(n, tips)
            print(f'numpy_banded elements={n} tip_100={tips[99]!r} tip_500={tips[499]!r} '
                  f'tip_1000={tips[999]!r} tip_5000={tips[4999]!r} '
                  f'peak={max(tips, key=abs)!r}')
        sys.exit(0)
    for n in [int(a) for a in sys.argv[1:]] or [40, 400]:
        best = min(run(n)[0] for _ in range(3))
        best_a = min(run_acceleration_form(n)[0] for _ in range(3))
        print(f'numpy_banded elements={n} solve_s={best:.4f} acceleration_form_solve_s={best_a:.4f}')
