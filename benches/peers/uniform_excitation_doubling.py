"""Why opensees_newmark.py does not use OpenSees' UniformExcitation pattern: after one 1 us
Newmark step from rest under a constant 10 m/s^2 root acceleration, the relative acceleration
of a 10-element cantilever is -20 m/s^2 with `elasticBeamColumn ... -mass -cMass` (the inertial
load applied twice) and -10 m/s^2 with `dispBeamColumn` (as it must be: a_1 = -r s + O(dt)).
Run: python3 uniform_excitation_doubling.py (needs openseespy)."""
from opensees_newmark import ops
from common import *
def first_accel(kind, n_el=10):
    ops.wipe(); ops.model('basic', '-ndm', 2, '-ndf', 3)
    h = LENGTH / n_el
    for i in range(n_el + 1): ops.node(i + 1, i * h, 0.0)
    ops.fix(1, 1, 1, 1)
    for i in range(2, n_el + 2): ops.fix(i, 1, 0, 0)
    ops.geomTransf('Linear', 1)
    if kind == 'disp':
        ops.section('Elastic', 1, E, AREA, I)
        ops.beamIntegration('Legendre', 1, 1, 4)
    for i in range(n_el):
        if kind == 'elastic':
            ops.element('elasticBeamColumn', i + 1, i + 1, i + 2, AREA, E, I, 1, '-mass', RHO * AREA, '-cMass')
        else:
            ops.element('dispBeamColumn', i + 1, i + 1, i + 2, 1, 1, '-mass', RHO * AREA, '-cMass')
    ops.timeSeries('Constant', 1, '-factor', 10.0)
    ops.pattern('UniformExcitation', 1, 2, '-accel', 1)
    ops.constraints('Plain'); ops.numberer('Plain'); ops.system('BandGeneral')
    ops.algorithm('Linear'); ops.integrator('Newmark', 0.5, 0.25); ops.analysis('Transient')
    dt = 1e-6
    ops.analyze(1, dt)
    return ops.nodeAccel(n_el + 1, 2), ops.nodeAccel(n_el // 2, 2)
for k in ('elastic', 'disp'):
    print(k, 'relative tip/mid acceleration after one 1 us step of a constant 10 m/s^2 base:', first_accel(k))
