#!/usr/bin/env python3
"""Accuracy bench (issue 13): simulated drives through `linsd replay --deterministic`, scored.

Each drive of a list (tools/bench-accuracy/<set>.tsv) is simulated with lins-sim, replayed with the
config.yaml that lins-sim wrote (no per-drive tuning), and its pure odometry (PO, odometry.tum),
map-refined odometry (MRO, mapped.tum) and IMU-rate stream (poses.tum) are scored with lins-eval.
Prints one row per drive and, per set, the distribution (median, p90, max) of end drift, ATE,
height drift (% of distance), max error, resets and degraded poses.

  bench_accuracy.py [--set dev|check|ci|all] [--jobs 2] [--markdown FILE] [--plots DIR]
                    [--bounds FILE] [--only NAME,...] [--seconds S]
  bench_accuracy.py --generate SET COUNT FIRST_SEED     (prints a randomised drive list)

The development set (dev) is for tuning; the check set (check) uses other seeds and is only
reported. `ci` is the small subset the test command runs with --bounds (exit 1 when a drive
breaks its bound).
"""
import argparse
import bisect
import concurrent.futures
import hashlib
import json
import math
import os
import random
import shlex
import statistics
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LISTS = os.path.join(ROOT, 'tools', 'bench-accuracy')
CLASSES = ['city', 'port', 'park', 'forest', 'parking', 'yard', 'hillforest', 'tunnel', 'carpark',
           'rural', 'offroad']


# ---------------------------------------------------------------------------------------------
# Drive lists

def generate(set_name, count, first_seed):
    """A randomised list: every class in turn, with what a user cannot control drawn per drive
    (sensor, return mode, IMU rate and errors, mount, extrinsic error in the config, start state,
    lidar-IMU time offset). Deterministic in (set_name, first_seed)."""
    rows = []
    for i in range(count):
        seed = first_seed + i
        rng = random.Random(f'{set_name}-{seed}')
        cls = CLASSES[i % len(CLASSES)]
        args = ['--scene', cls, '--seed', str(seed)]
        tags = []
        sensor = rng.choices(['vlp16', 'puck-hires', 'rs16'], [0.6, 0.2, 0.2])[0]
        args += ['--lidar', sensor]
        if sensor != 'vlp16':
            tags.append(sensor)
        if rng.random() < 0.2:
            args += ['--return', 'dual']
            tags.append('dual')
        rate = rng.choices([400, 200, 100], [0.7, 0.2, 0.1])[0]
        if rate != 400:
            args += ['--imu-rate', str(rate)]
            tags.append(f'imu{rate}')
        if rng.random() < 0.7:
            args += ['--imu-errors', 'realistic']
            tags.append('imu-errors')
        # Mount: a few degrees anywhere, sometimes tilted forward by 10-30 deg; lever arm <= 1 m.
        rpy = [rng.uniform(-5, 5) for _ in range(3)]
        if rng.random() < 0.3:
            rpy[1] = rng.uniform(10, 30)
            tags.append(f'tilt{rpy[1]:.0f}')
        xyz = [rng.uniform(-0.6, 0.6), rng.uniform(-0.5, 0.5), rng.uniform(0.1, 1.0)]
        args += ['--extrinsic-rpy-deg', ','.join(f'{v:.2f}' for v in rpy),
                 '--extrinsic-translation', ','.join(f'{v:.3f}' for v in xyz)]
        # A hand-measured mount: the config's extrinsic off by up to 2 deg / 8 cm.
        if rng.random() < 0.4:
            err_deg = [rng.uniform(-2, 2) for _ in range(3)]
            err_m = [rng.uniform(-0.08, 0.08) for _ in range(3)]
            args += ['--config-extrinsic-error-deg', ','.join(f'{v:.2f}' for v in err_deg),
                     '--config-extrinsic-error-m', ','.join(f'{v:.3f}' for v in err_m)]
            tags.append('extr-error')
        start = rng.random()
        if start < 0.25:
            args += ['--still', '0']
            tags.append('no-still')
        elif start < 0.5:  # restarted mid-drive, at a speed the class reaches
            v = rng.uniform(1.5, 2.5) if cls in ('parking', 'carpark') else rng.uniform(2.0, 8.0)
            args += ['--start-speed', f'{v:.1f}']
            tags.append(f'moving{v:.0f}')
        if rng.random() < 0.3:
            dt = rng.uniform(-0.02, 0.02)
            args += ['--lidar-time-offset', f'{dt:.4f}']
            tags.append('dt')
        name = f'{set_name}{i + 1:02d}-{cls}'
        rows.append((name, cls, 60, ' '.join(args), ','.join(tags) or 'mount only'))
    return rows


def read_list(set_name):
    """The drives of tools/bench-accuracy/SET.tsv (or of a .tsv file given by path)."""
    path = set_name if set_name.endswith('.tsv') else os.path.join(LISTS, f'{set_name}.tsv')
    set_name = os.path.basename(path)[:-4]
    drives = []
    with open(path) as f:
        for n, line in enumerate(f, 1):
            line = line.rstrip('\n')
            if not line or line.startswith('#'):
                continue
            cols = line.split('\t')
            if len(cols) != 5:
                sys.exit(f'bench-accuracy: {path}:{n}: want 5 tab-separated columns, got {len(cols)}')
            name, cls, seconds, args, tags = cols
            drives.append({'set': set_name, 'name': name, 'class': cls, 'seconds': float(seconds),
                           'args': shlex.split(args), 'tags': tags})
    return drives


# ---------------------------------------------------------------------------------------------
# Running one drive

def run(cmd, log):
    with open(log, 'a') as f:
        f.write('$ ' + ' '.join(shlex.quote(c) for c in cmd) + '\n')
        f.flush()
        return subprocess.run(cmd, stdout=f, stderr=subprocess.STDOUT).returncode


def binary_key(path):
    st = os.stat(path)
    return f'{st.st_size}-{st.st_mtime_ns}'


def simulate(b, work, drive):
    sim = os.path.join(b, 'tools', 'lins-sim', 'lins-sim')
    args = drive['args'] + ['--seconds', f"{drive['seconds']:g}"]
    key = hashlib.sha1((' '.join(args) + binary_key(sim)).encode()).hexdigest()[:12]
    d = os.path.join(work, 'sim', f"{drive['name']}-{key}")
    if not os.path.exists(os.path.join(d, 'meta.json')):
        if run([sim] + args + ['--out', d], os.path.join(work, 'logs', drive['name'] + '.log')):
            raise RuntimeError('lins-sim failed')
    return d


def evaluate(b, gt, est, out_json, log):
    if not os.path.exists(est) or os.path.getsize(est) == 0:
        return None
    ev = os.path.join(b, 'tools', 'lins-eval', 'lins-eval')
    if run([ev, '--gt', gt, '--est', est, '--json', out_json], log):
        return None
    with open(out_json) as f:
        return json.load(f)


def read_rows(path, width):
    rows = []
    with open(path) as f:
        for line in f:
            v = line.split('#', 1)[0].split()
            if len(v) == width:
                rows.append([float(x) for x in v])
    return rows


def quat_to_rot(x, y, z, w):
    n = math.sqrt(x * x + y * y + z * z + w * w)
    x, y, z, w = x / n, y / n, z / n, w / n
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]


def mat_vec(m, v):
    return [sum(m[i][k] * v[k] for k in range(3)) for i in range(3)]


def mat_mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def transpose(m):
    return [[m[j][i] for j in range(3)] for i in range(3)]


def solve3(m, v):
    """m^-1 v for a symmetric positive 3x3 (Cramer); None when singular."""
    det = (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
           - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
           + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]))
    if not det > 0.0:
        return None
    out = []
    for c in range(3):
        mc = [[v[i] if j == c else m[i][j] for j in range(3)] for i in range(3)]
        out.append((mc[0][0] * (mc[1][1] * mc[2][2] - mc[1][2] * mc[2][1])
                    - mc[0][1] * (mc[1][0] * mc[2][2] - mc[1][2] * mc[2][0])
                    + mc[0][2] * (mc[1][0] * mc[2][1] - mc[1][1] * mc[2][0])) / det)
    return out


STATUS_TRACKING = 1
OVERRIDES = []  # --override KEY=VALUE: config keys for every replay
COV_FLOOR_M2 = 1e-6  # (1 mm)^2 on each axis: the anchored error at the start is exactly zero


def consistency(gt_path, poses_path, cov_path):
    """Honest covariance (issue 17): each published pose's position error (anchored at the first
    pose, as lins-eval's end drift) against the position covariance published with it
    (poses.cov). Returns the share of poses inside 3 sigma on every axis, the NEES distribution
    and how many `tracking` poses had an error beyond 3 sigma."""
    gt = read_rows(gt_path, 8)
    est = read_rows(poses_path, 8)
    cov = read_rows(cov_path, 8)
    if not gt or not est or len(cov) != len(est):
        return None
    times = [g[0] for g in gt]

    def gt_at(t):
        i = bisect.bisect_left(times, t)
        if i <= 0:
            return gt[0][1:4], gt[0]
        if i >= len(gt):
            return gt[-1][1:4], gt[-1]
        a, b = gt[i - 1], gt[i]
        f = (t - a[0]) / (b[0] - a[0]) if b[0] > a[0] else 0.0
        return [a[k] + f * (b[k] - a[k]) for k in (1, 2, 3)], (a if f < 0.5 else b)

    first = next((k for k, c in enumerate(cov) if int(c[1]) != 0 and gt[0][0] <= est[k][0]
                  <= gt[-1][0]), None)
    if first is None:
        return None
    p_gt0, g0 = gt_at(est[first][0])
    e0 = est[first]
    r_anchor = mat_mul(quat_to_rot(*g0[4:8]), transpose(quat_to_rot(*e0[4:8])))
    nees, inside, tracking, tracking_out, errs, sigmas = [], 0, 0, 0, [], []
    for k in range(first, len(est)):
        t = est[k][0]
        if t > gt[-1][0] or int(cov[k][1]) == 0:  # after the ground truth, or initializing
            continue
        d = [est[k][i + 1] - e0[i + 1] for i in range(3)]
        p = mat_vec(r_anchor, d)
        g, _ = gt_at(t)
        err = [p[i] + p_gt0[i] - g[i] for i in range(3)]
        c = cov[k][2:8]
        m = [[c[0], c[1], c[2]], [c[1], c[3], c[4]], [c[2], c[4], c[5]]]
        m = mat_mul(mat_mul(r_anchor, m), transpose(r_anchor))
        for i in range(3):
            m[i][i] += COV_FLOOR_M2
        x = solve3(m, err)
        q = sum(err[i] * x[i] for i in range(3)) if x is not None else float('inf')
        nees.append(q)
        errs.append(math.sqrt(sum(x * x for x in err)))
        sigmas.append(math.sqrt(max(m[0][0] + m[1][1] + m[2][2], 0.0)))
        ok = all(abs(err[i]) <= 3.0 * math.sqrt(max(m[i][i], 0.0)) for i in range(3))
        inside += ok
        if int(cov[k][1]) == STATUS_TRACKING:
            tracking += 1
            tracking_out += not ok
    if not nees:
        return None
    return {'inside_3sigma_pct': 100.0 * inside / len(nees),
            'nees_median': statistics.median(nees), 'nees_p99': percentile(nees, 0.99),
            'tracking_beyond_3sigma': tracking_out, 'tracking_poses': tracking,
            'err_median_m': statistics.median(errs), 'sigma_median_m': statistics.median(sigmas),
            'poses': len(nees), 'inside': inside}


def counter(stats, key):
    return stats.get('counters', {}).get(key, 0)


def run_drive(b, work, drive):
    log = os.path.join(work, 'logs', drive['name'] + '.log')
    if os.path.exists(log):
        os.remove(log)
    res = {'drive': drive, 'error': None}
    t0 = time.monotonic()
    try:
        sim = simulate(b, work, drive)
        out = os.path.join(work, 'run', drive['name'])
        linsd = os.path.join(b, 'src', 'app', 'linsd')
        rc = run([linsd, 'replay', '-c', os.path.join(sim, 'config.yaml'),
                  '--lidar', os.path.join(sim, 'lidar.pcap'), '--imu', os.path.join(sim, 'imu.xlog'),
                  '--out', out, '--deterministic', '--no-progress', '--log-level', 'warn']
                 + [x for kv in OVERRIDES for x in ('--set', kv)], log)
        if rc:
            raise RuntimeError(f'linsd replay exited {rc}')
        gt = os.path.join(sim, 'groundtruth.tum')
        for kind, fname in (('po', 'odometry.tum'), ('mro', 'mapped.tum'), ('poses', 'poses.tum')):
            res[kind] = evaluate(b, gt, os.path.join(out, fname),
                                 os.path.join(out, kind + '.eval.json'), log)
        res['nees'] = consistency(gt, os.path.join(out, 'poses.tum'),
                                  os.path.join(out, 'poses.cov'))
        with open(os.path.join(out, 'stats.json')) as f:
            stats = json.load(f)
        published = max(sum(counter(stats, 'poses.' + k) for k in
                            ('initializing', 'tracking', 'degraded', 'imu_only', 'reset')), 1)
        res['resets'] = counter(stats, 'estimator.resets')  # every kind of reset
        res['degraded_pct'] = 100.0 * counter(stats, 'poses.degraded') / published
        res['tracking_pct'] = 100.0 * counter(stats, 'poses.tracking') / published
        res['sim'], res['out'] = sim, out
    except (RuntimeError, OSError, ValueError) as e:
        res['error'] = f'{e} (log: {log})'
    res['wall_s'] = time.monotonic() - t0
    return res


# ---------------------------------------------------------------------------------------------
# Reporting

METRICS = [  # (column, result kind, lins-eval key, format)
    ('PO drift %', 'po', 'end_drift_pct', '{:.2f}'),
    ('MRO drift %', 'mro', 'end_drift_pct', '{:.2f}'),
    ('poses drift %', 'poses', 'end_drift_pct', '{:.2f}'),
    ('PO ATE m', 'po', 'ate_rmse_4dof_m', '{:.2f}'),
    ('MRO ATE m', 'mro', 'ate_rmse_4dof_m', '{:.2f}'),
    ('PO height %', 'po', 'end_height_drift_pct', '{:.2f}'),
    ('MRO height %', 'mro', 'end_height_drift_pct', '{:.2f}'),
    ('MRO max err m', 'mro', 'max_error_anchored_m', '{:.2f}'),
]
EXTRA = [('resets', 'resets', '{:d}'), ('degraded %', 'degraded_pct', '{:.1f}')]
NEES = [('in 3σ %', 'inside_3sigma_pct', '{:.1f}'), ('NEES med', 'nees_median', '{:.2f}'),
        ('NEES p99', 'nees_p99', '{:.1f}'), ('tracking > 3σ', 'tracking_beyond_3sigma', '{:d}'),
        ('err med m', 'err_median_m', '{:.2f}'), ('σ med m', 'sigma_median_m', '{:.2f}')]


def nees_value(res, key):
    n = res.get('nees') if not res['error'] else None
    return None if n is None else n[key]
FAILED = float('inf')  # a drive without a score counts as the worst in the distribution


def value(res, kind, key):
    if res['error'] or res.get(kind) is None:
        return FAILED
    return res[kind][key]


def fmt(v, f):
    return 'FAIL' if v == FAILED else f.format(v)


def rows_for(results):
    header = (['drive', 'set-up', 'dist m'] + [m[0] for m in METRICS] + [e[0] for e in EXTRA]
              + [n[0] for n in NEES])
    rows = []
    for r in results:
        d = r['drive']
        dist = r['po']['distance_m'] if not r['error'] and r.get('po') else 0.0
        row = [d['name'], d['tags'], f'{dist:.0f}']
        row += [fmt(value(r, k, key), f) for _, k, key, f in METRICS]
        row += ['-' if r['error'] else f.format(r[key]) for _, key, f in EXTRA]
        row += ['-' if nees_value(r, key) is None else f.format(nees_value(r, key))
                for _, key, f in NEES]
        rows.append(row)
    return header, rows


def percentile(values, q):
    v = sorted(values)
    if not v:
        return float('nan')
    pos = (len(v) - 1) * q
    lo, hi = int(pos), min(int(pos) + 1, len(v) - 1)
    if v[hi] == FAILED:
        return FAILED if pos > lo or v[lo] == FAILED else v[lo]
    return v[lo] + (v[hi] - v[lo]) * (pos - lo)


def distribution(results):
    header = ['figure', 'median', 'p90', 'max']
    rows = []
    for name, kind, key, f in METRICS:
        vals = [value(r, kind, key) for r in results]
        rows.append([name] + [fmt(x, f) for x in (statistics.median(vals), percentile(vals, 0.9),
                                                  max(vals))])
    for name, key, f in EXTRA:
        vals = [r[key] for r in results if not r['error']]
        if vals:
            f2 = '{:.1f}'
            rows.append([name] + [f2.format(x) for x in (statistics.median(vals),
                                                         percentile(vals, 0.9), max(vals))])
    for name, key, f in NEES:
        vals = [nees_value(r, key) for r in results if nees_value(r, key) is not None]
        if vals:
            rows.append([name] + [f.format(x) if isinstance(x, int) else '{:.2f}'.format(x)
                                  for x in (statistics.median(vals), percentile(vals, 0.9),
                                            max(vals))])
    scored = [r['nees'] for r in results if not r['error'] and r.get('nees')]
    if scored:  # every pose of the set together: the ">= 99 % of poses inside 3 sigma"
        pooled = 100.0 * sum(n['inside'] for n in scored) / max(sum(n['poses'] for n in scored), 1)
        rows.append(['all poses in 3σ %'] + ['{:.2f}'.format(pooled)] + ['-', '-'])
    failed = sum(1 for r in results if r['error'])
    return header, rows, failed


def print_table(header, rows, out):
    widths = [max(len(str(x)) for x in col) for col in zip(header, *rows)]
    for row in [header] + rows:
        out.write('  '.join(str(x).ljust(w) for x, w in zip(row, widths)).rstrip() + '\n')


def markdown_table(header, rows):
    s = '| ' + ' | '.join(header) + ' |\n|' + '---|' * len(header) + '\n'
    for row in rows:
        s += '| ' + ' | '.join(str(x) for x in row) + ' |\n'
    return s


def plot_worst(results, plots_dir, set_name):
    """One top view + error-over-time plot of the worst drive (MRO end drift) per class."""
    os.makedirs(plots_dir, exist_ok=True)
    made = []
    by_class = {}
    for r in results:
        if r['error']:
            continue
        c = r['drive']['class']
        if c not in by_class or value(r, 'mro', 'end_drift_pct') > value(by_class[c], 'mro',
                                                                          'end_drift_pct'):
            by_class[c] = r
    script = os.path.join(ROOT, 'tools', 'plot_trajectory.py')
    python = '/usr/bin/python3' if os.path.exists('/usr/bin/python3') else 'python3'
    for c, r in sorted(by_class.items()):
        png = os.path.join(plots_dir, f'{set_name}-worst-{c}.png')
        title = (f"{r['drive']['name']} ({r['drive']['tags']}): PO {value(r, 'po', 'end_drift_pct'):.2f} %,"
                 f" MRO {value(r, 'mro', 'end_drift_pct'):.2f} %")
        cmd = [python, script, '--gt', os.path.join(r['sim'], 'groundtruth.tum'),
               '--traj', os.path.join(r['out'], 'odometry.tum') + ':PO',
               '--traj', os.path.join(r['out'], 'mapped.tum') + ':MRO', '--out', png,
               '--title', title]
        if subprocess.run(cmd, stdout=subprocess.DEVNULL).returncode == 0:
            made.append((c, r['drive']['name'], png))
    return made


def check_bounds(results, path):
    """Each line of the bounds file: DRIVE  KIND.KEY  MAX. Returns the list of violations."""
    bad = []
    by_name = {r['drive']['name']: r for r in results}
    with open(path) as f:
        for n, line in enumerate(f, 1):
            line = line.split('#', 1)[0].split()
            if not line:
                continue
            name, what, limit = line
            if name not in by_name:
                bad.append(f'{path}:{n}: drive {name} was not run')
                continue
            r = by_name[name]
            kind, _, key = what.partition('.')
            if kind == 'run':
                v = r.get(key, FAILED)
            elif kind == 'nees':
                v = nees_value(r, key)
                v = FAILED if v is None else v
            else:
                v = value(r, kind, key)
            if r['error'] or not v <= float(limit):
                bad.append(f"{name}: {what} = {fmt(v, '{:.3f}')} > bound {limit}"
                           + (f" ({r['error']})" if r['error'] else ''))
    return bad


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument('--set', default='all',
                    help='dev | check | ci | all (= dev and check) | FILE.tsv, comma-separated')
    ap.add_argument('--jobs', type=int, default=int(os.environ.get('LINS_JOBS', '2')))
    ap.add_argument('--build', default=os.environ.get('LINS_BUILD_DIR', os.path.join(ROOT, 'build')))
    ap.add_argument('--work', default=None, help='scratch directory (default BUILD/bench-accuracy)')
    ap.add_argument('--only', default='', help='comma-separated drive names')
    ap.add_argument('--seconds', type=float, default=None, help='override every drive length')
    ap.add_argument('--markdown', default=None, help='append the tables to this Markdown file')
    ap.add_argument('--plots', default=None, help='plot the worst drive per class into DIR')
    ap.add_argument('--bounds', default=None, help='check the drives against a bounds file')
    ap.add_argument('--override', action='append', default=[], metavar='KEY=VALUE',
                    help='a config key passed to linsd replay as --set KEY=VALUE (repeatable)')
    ap.add_argument('--generate', nargs=3, metavar=('SET', 'COUNT', 'FIRST_SEED'))
    a = ap.parse_args()

    if a.generate:
        s, count, first = a.generate[0], int(a.generate[1]), int(a.generate[2])
        print(f'# {s} set: generated by bench_accuracy.py --generate {s} {count} {first}')
        print('# name\tclass\tseconds\tlins-sim arguments\tset-up tags')
        for row in generate(s, count, first):
            print('\t'.join(str(x) for x in row))
        return 0

    OVERRIDES.extend(a.override)
    b = os.path.abspath(a.build)
    work = os.path.abspath(a.work or os.path.join(b, 'bench-accuracy'))
    os.makedirs(os.path.join(work, 'logs'), exist_ok=True)
    sets = ['dev', 'check'] if a.set == 'all' else a.set.split(',')
    only = set(x for x in a.only.split(',') if x)
    drives = []
    for i, s in enumerate(sets):
        listed = read_list(s)
        sets[i] = listed[0]['set'] if listed else s
        for d in listed:
            if only and d['name'] not in only:
                continue
            if a.seconds:
                d['seconds'] = a.seconds
            drives.append(d)
    t0 = time.monotonic()
    results = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(a.jobs, 1)) as pool:
        futures = {pool.submit(run_drive, b, work, d): d['name'] for d in drives}
        for fut in concurrent.futures.as_completed(futures):
            r = fut.result()
            results[futures[fut]] = r
            status = r['error'] or f"PO {fmt(value(r, 'po', 'end_drift_pct'), '{:.2f}')} %, " \
                                   f"MRO {fmt(value(r, 'mro', 'end_drift_pct'), '{:.2f}')} %"
            print(f"[{len(results)}/{len(drives)}] {futures[fut]}: {status} ({r['wall_s']:.0f} s)",
                  flush=True)
    wall = time.monotonic() - t0
    md = ''
    for s in sets:
        rs = [results[d['name']] for d in drives if d['set'] == s]
        if not rs:
            continue
        header, rows = rows_for(rs)
        print(f'\n== {s} set: {len(rs)} drives')
        print_table(header, rows, sys.stdout)
        dh, drows, failed = distribution(rs)
        print(f'\n-- {s} set distribution ({len(rs)} drives, {failed} without a score)')
        print_table(dh, drows, sys.stdout)
        md += f'\n### {s} set: per drive\n\n' + markdown_table(header, rows)
        md += f'\n### {s} set: distribution ({len(rs)} drives, {failed} failed)\n\n'
        md += markdown_table(dh, drows)
        if a.plots:
            for c, name, png in plot_worst(rs, a.plots, s):
                rel = os.path.relpath(png, os.path.dirname(os.path.abspath(a.markdown))) \
                    if a.markdown else png
                md += f'\n{s} set, worst {c} drive ({name}):\n\n![{name}]({rel})\n'
    print(f'\nbench-accuracy: {len(drives)} drives in {wall:.0f} s wall ({a.jobs} jobs)')
    if a.markdown:
        with open(a.markdown, 'a') as f:
            f.write(md)
    if a.bounds:
        bad = check_bounds(list(results.values()), a.bounds)
        for line in bad:
            print('BOUND BROKEN: ' + line)
        print(f"bench-accuracy: bounds {a.bounds}: {'all met' if not bad else f'{len(bad)} broken'}")
        return 1 if bad else 0
    return 0


if __name__ == '__main__':
    sys.exit(main())
