"""OpenSees peer: elasticBeamColumn cantilever (consistent mass), BandSPD, Newmark (0.5, 0.25),
factor once (Linear algorithm with -factorOnce). Prints the solve time, or the tip history.

The root acceleration s(t) is applied as the equivalent load pattern. `eleLoad -beamUniform
-rho A` scaled by s(t) has, for Hermite elements, the work-equivalent nodal loads
(q h/2, q h^2/12, q h/2, -q h^2/12) = `-M_e 1 s` of the consistent mass: summed, `-(M_ff r +
M_fa 1_a) s`, which includes the clamped root's translation coupling M_fa (boomdyn's one-way
load). The peer problem's load is `-M_ff r s` (free DOFs only, what `UniformExcitation`
defines; see boomdyn::reference::peer_problem), so a nodal load `+ rho A h/420 (54, -13 h) s`
at node 2 removes that coupling exactly. (`UniformExcitation` itself is not used: with
`elasticBeamColumn ... -mass` it applies the inertial load twice, the first step's relative
acceleration coming out as -2 s instead of -s, so the tip doubles; `dispBeamColumn` does not.)

OpenSees starts Newmark from zero acceleration; the script sets the initial acceleration from
equilibrium, `M_ff a_0 = -M_ff r s_0` (at rest), i.e. a_0 = -s_0 on every free deflection DOF (zero
for the peer problem, whose s_0 = 0; -10 m/s^2 for the 'time-zero' start of common.py)."""
import ctypes
import importlib.util
import os
import sys
import time
from common import *


def import_opensees():
    """Imports openseespy.opensees. openseespy 3.7's Linux wheel bundles libblas.so.3 next to
    liblapack.so.3 in openseespylinux/lib, but only opensees.so carries the RUNPATH $ORIGIN/lib:
    liblapack's own dependency on libblas.so.3 is looked up on the system path and fails on a
    machine without a system BLAS ("Failed to import openseespy on Linux"). Preloading the
    bundled libblas with RTLD_GLOBAL satisfies it."""
    spec = importlib.util.find_spec('openseespylinux')
    if spec is not None and spec.submodule_search_locations:
        for folder in spec.submodule_search_locations:
            blas = os.path.join(folder, 'lib', 'libblas.so.3')
            if os.path.exists(blas):
                ctypes.CDLL(blas, mode=ctypes.RTLD_GLOBAL)
                break
    import openseespy.opensees as ops
    return ops


ops = import_opensees()


def run(n_el, record=None, start='first-step', initial_acceleration=True):
    """5000 steps on n_el elements. Returns (solve time in s, analyze's status, final tip);
    with `record` (a list) the tip w(L) at every step 1..5000 is appended to it (one analyze
    call per step: not timed). `initial_acceleration=False` keeps OpenSees' zero start."""
    ops.wipe()
    ops.model('basic', '-ndm', 2, '-ndf', 3)
    h = LENGTH / n_el
    for i in range(n_el + 1):
        ops.node(i + 1, i * h, 0.0)
    ops.fix(1, 1, 1, 1)
    for i in range(2, n_el + 2):
        ops.fix(i, 1, 0, 0)  # axial DOF fixed: bending only
    ops.geomTransf('Linear', 1)
    for i in range(n_el):
        ops.element('elasticBeamColumn', i + 1, i + 1, i + 2, AREA, E, I, 1,
                    '-mass', RHO * AREA, '-cMass')
    alpha, beta = rayleigh()
    ops.rayleigh(alpha, 0.0, 0.0, beta)
    times = [k * DT for k in range(STEPS + 1)]
    values = [input_at(k, start) for k in range(STEPS + 1)]
    ops.timeSeries('Path', 1, '-time', *times, '-values', *values)
    ops.pattern('Plain', 1, 1)
    ops.eleLoad('-ele', *range(1, n_el + 1), '-type', '-beamUniform', -RHO * AREA)
    # minus the root's share (module doc): + rho A h / 420 (54, -13 h) at node 2
    m_h = RHO * AREA * h / 420.0
    ops.load(2, 0.0, 54.0 * m_h, -13.0 * h * m_h)
    if initial_acceleration:  # from equilibrium (module doc)
        for node in range(2, n_el + 2):
            ops.setNodeAccel(node, 2, -values[0], '-commit')
    ops.constraints('Plain')
    ops.numberer('Plain')
    ops.system('BandSPD')
    ops.test('NormDispIncr', 1e-12, 10)
    ops.algorithm('Linear', '-factorOnce')
    ops.integrator('Newmark', 0.5, 0.25)
    ops.analysis('Transient')
    if record is not None:
        ok = 0
        for _ in range(STEPS):
            ok |= ops.analyze(1, DT)
            record.append(ops.nodeDisp(n_el + 1, 2))
        return 0.0, ok, record[-1]
    t0 = time.perf_counter()
    ok = ops.analyze(STEPS, DT)
    t1 = time.perf_counter()
    tip = ops.nodeDisp(n_el + 1, 2)
    return t1 - t0, ok, tip


if __name__ == '__main__':
    if sys.argv[1:2] == ['tips']:  # tip w(L) at steps 100, 500, 1000, 5000 and the peak
        for n in [int(a) for a in sys.argv[2:]] or [40, 400]:
            tips = []
            run(n, tips)
            tips.insert(0, 0.0)  # step 0: at rest
            print(f'opensees elements={n} tip_100={tips[100]!r} tip_500={tips[500]!r} '
                  f'tip_1000={tips[1000]!r} tip_5000={tips[5000]!r} '
                  f'peak={max(tips, key=abs)!r}')
        sys.exit(0)
    for n in [int(a) for a in sys.argv[1:]] or [40, 400]:
        best = min(run(n)[0] for _ in range(3))
        print(f'opensees elements={n} solve_s={best:.4f}')
