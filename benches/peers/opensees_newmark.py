"""OpenSees peer: elasticBeamColumn cantilever, BandSPD, Newmark (0.5, 0.25), factor once
(Linear algorithm with -factorOnce), uniform base excitation. Prints the solve time only."""
import sys, time
import openseespy.opensees as ops
from common import *


def run(n_el, record=None):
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
    values = [accel(t) for t in times]
    ops.timeSeries('Path', 1, '-time', *times, '-values', *values)
    ops.pattern('UniformExcitation', 1, 2, '-accel', 1)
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
            print(f'opensees elements={n} tip_100={tips[99]!r} tip_500={tips[499]!r} '
                  f'tip_1000={tips[999]!r} tip_5000={tips[4999]!r} '
                  f'peak={max(tips, key=abs)!r}')
        sys.exit(0)
    for n in [int(a) for a in sys.argv[1:]] or [40, 400]:
        best = min(run(n)[0] for _ in range(3))
        print(f'opensees elements={n} solve_s={best:.4f}')
