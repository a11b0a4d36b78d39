#!/usr/bin/env python3
"""Stances and strides of the pyshoe-vicon trials (docs/simulator.md, "Running foot").

Usage: python3 scripts/pyshoe-stances.py data/real/pyshoe-vicon/2017-12-15-18-01-18 [more trials]
A stance is a run of >= 8 samples (40 ms) with Vicon horizontal speed < 0.25 m/s (central difference over
4 samples). Per stride (stance centre to stance centre): stance and swing time, length, speed, peak Vicon speed
and its ratio to the stride speed; per stance: the stillest 30 ms mean |gyro| and the peak |accel| within
40 ms of its start (heel strike). Prints median, min and max.
"""
import csv, math, sys


def rows(path):
    return [list(map(float, r)) for r in list(csv.reader(open(path)))[1:]]


def main(trials):
    for trial in trials:
        imu, tr = rows(trial + ".imu.csv"), rows(trial + ".truth.csv")
        n, dt = len(imu), (imu[-1][0] - imu[0][0]) / (len(imu) - 1)
        sp = [0.0] * n
        for k in range(2, n - 2):
            sp[k] = math.hypot(tr[k + 2][1] - tr[k - 2][1], tr[k + 2][2] - tr[k - 2][2]) / (4 * dt)
        segs, k = [], 2
        while k < n - 2:
            if sp[k] < 0.25:
                j = k
                while j < n - 2 and sp[j] < 0.25:
                    j += 1
                if j - k >= 8:
                    segs.append((k, j))
                k = j
            else:
                k += 1
        w = [math.sqrt(sum(c * c for c in r[4:7])) for r in imu]
        out = {k: [] for k in ("stance_s", "swing_s", "stride_m", "speed_mps", "peak_mps", "peak/speed",
                               "still30_radps", "heel_strike_g")}
        for i in range(1, len(segs) - 1):
            (a, b), (na, nb) = segs[i], segs[i + 1]
            ca, cb = (a + b) // 2, (na + nb) // 2
            length = math.hypot(tr[cb][1] - tr[ca][1], tr[cb][2] - tr[ca][2])
            v = length / ((cb - ca) * dt)
            out["stance_s"].append((b - a) * dt)
            out["swing_s"].append((na - b) * dt)
            out["stride_m"].append(length)
            out["speed_mps"].append(v)
            out["peak_mps"].append(max(sp[b:na]))
            out["peak/speed"].append(max(sp[b:na]) / v if v > 0.3 else float("nan"))
            out["still30_radps"].append(min(sum(w[k:k + 6]) / 6 for k in range(a, b - 5)))
            out["heel_strike_g"].append(max(math.sqrt(sum(c * c for c in imu[k][1:4])) for k in range(a - 8, a + 8)) / 9.80665)
        print(trial, f"({len(segs)} stances)")
        for k, v in out.items():
            v = sorted(x for x in v if x == x)
            print(f"  {k:14s} median {v[len(v) // 2]:7.3f}  min {v[0]:7.3f}  max {v[-1]:7.3f}")


if __name__ == "__main__":
    main(sys.argv[1:])
