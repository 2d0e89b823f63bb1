"""The issue's peer problem, shared by the peer scripts (= boomdyn::reference::PeerProblem):
a 5 m type A cantilever (paper Table 2), Rayleigh damping 0.12 at modes 1 and 2, driven by a
rectangular root-acceleration pulse (10 m/s^2 for 0.09 s), Newmark average acceleration,
dt = 1 ms, 5000 steps, from rest.

The pulse is sampled at the step ends, s_k = s(k dt). Two starts (`START`):
- 'first-step' (the peer problem): s_0 = 0, s_1..s_89 = 10, so the initial acceleration from
  equilibrium, M a_0 = -M r s_0, is zero;
- 'time-zero': s_0..s_89 = 10, so a_0 = -r s_0 (every free deflection DOF accelerates at
  -10 m/s^2 relative to the root): the check that each code starts from equilibrium."""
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


STARTS = ('first-step', 'time-zero')


def input_at(k, start='first-step'):
    """The root acceleration the step ending at t = k dt sees, m/s^2 (see the module doc)."""
    if k == 0 and start == 'first-step':
        return 0.0
    return accel(k * DT)
