"""The issue's peer problem, shared by the peer scripts: a 5 m type A cantilever (paper
Table 2), Rayleigh damping 0.12 at modes 1 and 2, driven by a rectangular root-acceleration
pulse (10 m/s^2 for 0.09 s), Newmark average acceleration, dt = 1 ms, 5000 steps."""
import math

E, RHO, AREA, I = 6.9e10, 2700.0, 1.61e-3, 0.887e-7
LENGTH = 5.0
ZETA = 0.12
DT, STEPS = 1e-3, 5000
PULSE_ACCEL, PULSE_DURATION = 10.0, 0.09
BETA_L = [1.87510407, 4.69409113]


def rayleigh():
    """alpha, beta giving ZETA at the first two cantilever modes (closed form)."""
    c = math.sqrt(E * I / (RHO * AREA))
    w1, w2 = [(b / LENGTH) ** 2 * c for b in BETA_L]
    alpha = 2 * ZETA * w1 * w2 / (w1 + w2)
    beta = 2 * ZETA / (w1 + w2)
    return alpha, beta


def accel(t):
    return PULSE_ACCEL if t < PULSE_DURATION - 1e-12 else 0.0
