#!/usr/bin/env python3
"""Top view of ground truth and estimated trajectories (e.g. PO and MRO) and their position
error over time. Each estimate is anchored at the ground-truth pose at its first timestamp, as
lins-eval's end-point drift is.

  plot_trajectory.py --gt groundtruth.tum --traj odometry.tum:PO --traj mapped.tum:MRO --out o.png
"""
import argparse
import sys

import numpy as np


def read_tum(path):
    rows = []
    with open(path) as f:
        for line in f:
            line = line.split('#', 1)[0].split()
            if len(line) == 8:
                rows.append([float(v) for v in line])
    if not rows:
        sys.exit(f"plot_trajectory: {path} holds no poses")
    a = np.array(rows)
    return a[np.argsort(a[:, 0])]


def quat_to_rot(q):  # x y z w
    x, y, z, w = q / np.linalg.norm(q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def interp_positions(gt, t):
    return np.stack([np.interp(t, gt[:, 0], gt[:, i]) for i in (1, 2, 3)], axis=1)


def anchored(gt, est):
    """Estimate positions mapped so its first pose coincides with GT at that time."""
    inside = (est[:, 0] >= gt[0, 0]) & (est[:, 0] <= gt[-1, 0])
    est = est[inside]
    if len(est) == 0:
        return est, None
    i = np.searchsorted(gt[:, 0], est[0, 0])
    i = min(max(i, 0), len(gt) - 1)
    r_gt = quat_to_rot(gt[i, 4:8])
    r_est = quat_to_rot(est[0, 4:8])
    r = r_gt @ r_est.T
    p_gt0 = interp_positions(gt, est[:1, 0])[0]
    p = (r @ (est[:, 1:4] - est[0, 1:4]).T).T + p_gt0
    return est, p


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument('--gt', required=True)
    ap.add_argument('--traj', action='append', default=[], help='FILE[:LABEL], repeatable')
    ap.add_argument('--out', required=True)
    ap.add_argument('--title', default='')
    args = ap.parse_args()

    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt

    gt = read_tum(args.gt)
    fig, (ax_top, ax_err) = plt.subplots(1, 2, figsize=(13, 6))
    ax_top.plot(gt[:, 1], gt[:, 2], 'k-', lw=2, label='GT')
    ax_top.plot(gt[0, 1], gt[0, 2], 'go', label='start')
    t0 = gt[0, 0]
    for spec in args.traj:
        path, _, label = spec.partition(':')
        label = label or path.rsplit('/', 1)[-1]
        est, p = anchored(gt, read_tum(path))
        if p is None:
            print(f"plot_trajectory: {path} does not overlap the ground truth", file=sys.stderr)
            continue
        ax_top.plot(p[:, 0], p[:, 1], lw=1.2, label=label)
        err = np.linalg.norm(p - interp_positions(gt, est[:, 0]), axis=1)
        ax_err.plot(est[:, 0] - t0, err, lw=1.2, label=label)
    ax_top.set_xlabel('x [m]')
    ax_top.set_ylabel('y [m]')
    ax_top.set_aspect('equal', adjustable='datalim')
    ax_top.grid(True, alpha=0.3)
    ax_top.legend()
    ax_top.set_title(args.title or 'top view (estimates anchored at the start)')
    ax_err.set_xlabel('time since start [s]')
    ax_err.set_ylabel('position error [m]')
    ax_err.grid(True, alpha=0.3)
    ax_err.legend()
    ax_err.set_title('error over time')
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)


if __name__ == '__main__':
    main()
