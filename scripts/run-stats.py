#!/usr/bin/env python3
"""Running-stride statistics of simulated run-ups (docs/simulator.md, "Running foot").

Usage: kicktrack simulate --seed 1 --count 20 --scenario runup --ideal --rate-hz 1000 --out D
       python3 scripts/run-stats.py D
Reads each D/kick-*/ (truth.csv, recording.xio.csv, truth.json) and prints min / median / max over all stances
and strides: contact time, time with horizontal speed < 0.25 m/s, stillest 30 ms mean |gyro|, peak |specific force|
within 30 ms of heel strike, peak |gyro| from heel off to toe off, peak horizontal speed in a stride / stride speed,
highest sensor point above the first sample, peak horizontal speed while the foot is flat.
"""
import csv, glob, json, math, sys


def rows(path):
    return [list(map(float, r)) for r in list(csv.reader(open(path)))[1:]]


def main(folder):
    agg = {k: [] for k in ("contact_s", "below_0.25mps_s", "still30_radps", "heel_strike_g", "push_off_radps",
                           "peak_speed/stride_speed", "rise_m", "flat_speed_mps", "stride_peak_g", "speed_mps",
                           "stride_m", "swing_s")}
    for d in sorted(glob.glob(folder + "/kick-*")):
        tr, rec = rows(d + "/truth.csv"), rows(d + "/recording.xio.csv")
        j = json.load(open(d + "/truth.json"))
        n, dt, z0 = len(tr), tr[1][0] - tr[0][0], tr[0][3]
        idx = lambda ts: min(max(0, round(ts / dt)), n - 1)
        hs = [math.hypot(r[4], r[5]) for r in tr]
        w = [math.sqrt(sum((c * math.pi / 180) ** 2 for c in r[1:4])) for r in rec]
        f = [math.sqrt(sum(c * c for c in r[4:7])) for r in rec]
        win, m30 = max(1, round(0.03 / dt)), round(0.03 / dt)
        for s in j["truth_stances"]:
            if s["toe_off_s"] is None:
                continue
            a, fl, ho, to = (idx(s[k]) for k in ("touchdown_s", "flat_s", "heel_off_s", "toe_off_s"))
            agg["contact_s"].append((to - a) * dt)
            agg["below_0.25mps_s"].append(sum(1 for k in range(a - m30, to + m30) if hs[k] < 0.25) * dt)
            agg["still30_radps"].append(min(sum(w[k:k + win]) / win for k in range(a, to - win + 1)))
            agg["heel_strike_g"].append(max(f[a - m30:a + m30]))
            agg["push_off_radps"].append(max(w[ho:to + 1]))
            agg["flat_speed_mps"].append(max(hs[fl:ho + 1]))
        for s in j["truth_strides"]:
            a, b = idx(s["start_s"]), idx(s["end_s"])
            agg["peak_speed/stride_speed"].append(max(hs[a:b]) / s["speed_mps"])
            agg["rise_m"].append(max(tr[k][3] for k in range(a, b)) - z0)
            agg["stride_peak_g"].append(max(f[a:b]))
            agg["speed_mps"].append(s["speed_mps"])
            agg["stride_m"].append(s["length_m"])
            agg["swing_s"].append(s["swing_s"])
    for k, v in agg.items():
        v = sorted(v)
        print(f"{k:24s} {v[0]:6.2f} / {v[len(v) // 2]:6.2f} / {v[-1]:6.2f}   (n = {len(v)})")


if __name__ == "__main__":
    main(sys.argv[1])
