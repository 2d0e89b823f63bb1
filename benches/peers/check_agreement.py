"""Agreement check: OpenSees, NumPy and boomdyn on the peer problem (common.py =
boomdyn::reference::PeerProblem), tip history w(L) at all 5001 steps, plus their solve times.

The three solve the same discrete equations (Hermite elements, consistent mass, Rayleigh
damping, load -M_ff r s(t), Newmark average acceleration from equilibrium), so they may differ
only by rounding: every pair among boomdyn, OpenSees and NumPy (acceleration form) must agree
to AGREEMENT_OF_PEAK of the peak tip, at each mesh and for both starts of common.py. Also shown,
not gated: NumPy's displacement form (its `4 (x_(n+1) - x_n) / dt^2` cancellation grows as N^4,
tests/fe_peer_problem.rs) and, for the 'time-zero' start, OpenSees left at its own zero initial
acceleration (which must then disagree, or the start would not test the initial acceleration).

usage: python3 benches/peers/check_agreement.py [--elements N ...] [--starts S ...]
       [--repeat R] [--boomdyn-tips FILE] [--dev]
  --elements      meshes (default 40 400)
  --starts        first-step and/or time-zero (default both)
  --repeat        timed runs per code, best taken (default 1; 0: no timing)
  --boomdyn-tips  boomdyn's JSON lines (examples/peer_tip.rs format) instead of running
                  `cargo run --release --example peer_tip` (tests/it/fe/peers.rs passes its own)
  --dev           build the example with the dev profile instead of release
Exit status: 0 agreement met, or "skipped: openseespy not installed"; 1 an agreement failed;
2 bad usage or a code failed to run."""
import argparse
import importlib.util
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from common import STARTS, STEPS  # noqa: E402

# The target. Same equations, so only rounding separates the codes; measured at most
# ~1e-7 of peak at 400 elements (README), well inside.
AGREEMENT_OF_PEAK = 1e-6


def boomdyn_runs(args):
    if args.boomdyn_tips:
        with open(args.boomdyn_tips) as f:
            lines = [json.loads(line) for line in f if line.strip()]
    else:
        lines = []
        for start in args.starts:
            cmd = ['cargo', 'run', '--quiet', '--example', 'peer_tip', '--']
            if not args.dev:
                cmd.insert(2, '--release')
            cmd += ['--start', start, '--repeat', str(max(args.repeat, 1))]
            cmd += [str(n) for n in args.elements]
            out = subprocess.run(cmd, cwd=os.path.join(HERE, '..', '..'), check=True,
                                 stdout=subprocess.PIPE, text=True).stdout
            lines += [json.loads(line) for line in out.splitlines() if line.strip()]
    return {(d['start'], d['elements']): d for d in lines}


def deviation(a, b, peak):
    return max(abs(x - y) for x, y in zip(a, b)) / peak


def fmt_time(t):
    return '' if t is None else f'{t:.4g}'


def main():
    p = argparse.ArgumentParser(add_help=True)
    p.add_argument('--elements', type=int, nargs='+', default=[40, 400])
    p.add_argument('--starts', nargs='+', choices=STARTS, default=list(STARTS))
    p.add_argument('--repeat', type=int, default=1)
    p.add_argument('--boomdyn-tips')
    p.add_argument('--dev', action='store_true')
    args = p.parse_args()
    if any(n < 1 for n in args.elements) or args.repeat < 0:
        p.error('elements must be >= 1 and repeat >= 0')

    if importlib.util.find_spec('openseespy') is None:
        print('skipped: openseespy not installed')
        return 0
    try:
        import numpy_banded_newmark as nb
        import opensees_newmark as osn
    except Exception as e:  # installed but not importable: a real failure
        print(f'error: cannot import a peer: {e}', file=sys.stderr)
        return 2
    try:
        ours = boomdyn_runs(args)
    except (subprocess.CalledProcessError, OSError, ValueError) as e:
        print(f'error: boomdyn run failed: {e}', file=sys.stderr)
        return 2

    def best(f):
        times = [f() for _ in range(args.repeat)]
        return min(times) if times else None

    failed = False
    print(f'agreement target: {AGREEMENT_OF_PEAK:g} of peak, max over the {STEPS + 1} steps')
    print('| start | elements | code | solve s | max dev. from boomdyn / peak | gated |')
    print('|---|---|---|---|---|---|')
    for start in args.starts:
        for n in args.elements:
            key = (start, n)
            if key not in ours:
                print(f'error: no boomdyn tips for start={start} elements={n}', file=sys.stderr)
                return 2
            b = ours[key]['tip_m']
            if len(b) != STEPS + 1:
                print(f'error: boomdyn gave {len(b)} tips, want {STEPS + 1}', file=sys.stderr)
                return 2
            rec = []
            _, ok, _ = osn.run(n, rec, start)
            if ok != 0:
                print(f'error: OpenSees analyze failed ({ok}) at {n} elements', file=sys.stderr)
                return 2
            o = [0.0] + rec
            rec = []
            nb.run_acceleration_form(n, start, rec)
            na = [0.0] + [float(x) for x in rec]
            rec = []
            nb.run(n, rec, start)
            nd = [0.0] + [float(x) for x in rec]
            peak = max(abs(x) for x in b)
            if not peak > 0.0:
                print('error: boomdyn tip is identically zero', file=sys.stderr)
                return 2
            gated = {'OpenSees': o, 'NumPy acceleration form': na}
            pairs = [deviation(o, b, peak), deviation(na, b, peak), deviation(o, na, peak)]
            t_os = best(lambda: osn.run(n, None, start)[0])
            t_na = best(lambda: nb.run_acceleration_form(n, start)[0])
            t_nd = best(lambda: nb.run(n, None, start)[0])
            solve = ours[key].get('solve_s') if args.repeat else None
            setup = ours[key].get('setup_s') if args.repeat else None
            label = 'boomdyn' + (f' (set-up {setup:.3g} s)' if setup is not None else '')
            print(f'| {start} | {n} | {label} | {fmt_time(solve)} | 0 (peak {peak:.6g} m) | yes |')
            for (name, tips), t in zip(gated.items(), [t_os, t_na]):
                print(f'| {start} | {n} | {name} | {fmt_time(t)} | '
                      f'{deviation(tips, b, peak):.2e} | yes |')
            print(f'| {start} | {n} | NumPy displacement form | {fmt_time(t_nd)} | '
                  f'{deviation(nd, b, peak):.2e} | no |')
            print(f'| {start} | {n} | OpenSees vs NumPy acceleration form | | '
                  f'{pairs[2]:.2e} | yes |')
            if max(pairs) > AGREEMENT_OF_PEAK:
                failed = True
                print(f'FAIL: start={start} elements={n}: max pairwise deviation '
                      f'{max(pairs):.2e} of peak > {AGREEMENT_OF_PEAK:g}')
            if start == 'time-zero':
                rec = []
                osn.run(n, rec, start, initial_acceleration=False)
                z = deviation([0.0] + rec, b, peak)
                print(f'| {start} | {n} | OpenSees, zero initial acceleration | | {z:.2e} '
                      f'| must exceed target |')
                if not z > AGREEMENT_OF_PEAK:
                    failed = True
                    print('FAIL: the time-zero start does not distinguish the initial '
                          'acceleration')
    print('FAILED' if failed else 'agreement met')
    return 1 if failed else 0


if __name__ == '__main__':
    sys.exit(main())
