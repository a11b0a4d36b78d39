#!/usr/bin/env python3
"""Writes the broken and awkward recordings of tests/data/bad/ from the bundled
example (examples/gentle-kick). cases.tsv says what kicktrack must do with each.
Run from anywhere: python3 tests/data/bad/make_corpus.py (deterministic)."""
import json
import os
import random

here = os.path.dirname(os.path.abspath(__file__))
example = os.path.join(here, "..", "..", "..", "examples", "gentle-kick")
xio = open(os.path.join(example, "recording.xio.csv"), newline="").read()
hexlog = open(os.path.join(example, "recording.hex.txt"), newline="").read()
header, *rows = xio.rstrip("\n").split("\n")
rng = random.Random(20)


def put(name, text, mode="w"):
    with open(os.path.join(here, name), mode, newline="" if mode == "w" else None) as f:
        f.write(text)


def xio_rows(fn):
    """x-io text with every row mapped by fn(index, list of 7 floats) -> list or None (dropped)."""
    out = [header]
    for i, r in enumerate(rows):
        v = fn(i, [float(x) for x in r.split(",")])
        if v is not None:
            out.append(",".join(f"{x:.9g}" for x in v))
    return "\n".join(out) + "\n"


put("empty.csv", "")
put("only_header.xio.csv", header + "\n")
put("bom.xio.csv", "\ufeff" + xio)
put("bom.hex.txt", "\ufeff" + hexlog)
put("cr_only.xio.csv", xio.replace("\n", "\r"))
put("cr_only.hex.txt", hexlog.replace("\n", "\r"))
put("crlf.xio.csv", xio.replace("\n", "\r\n"))
put("truncated_last_line.xio.csv", xio.rstrip("\n")[:-12])
lines = xio.rstrip("\n").split("\n")
put("mixed_delimiters.xio.csv", "\n".join(lines[:400] + [l.replace(",", ";") for l in lines[400:]]) + "\n")
put("ms_under_seconds_header.xio.csv", xio_rows(lambda i, v: [v[0] * 1000.0] + v[1:]))
put("mps2_as_g.xio.csv", xio_rows(lambda i, v: v[:4] + [a * 9.80665 for a in v[4:]]))
put("stuck_gyro_axis.xio.csv", xio_rows(lambda i, v: [v[0], 0.0] + v[2:]))
put("dead_sensor_zeros.xio.csv", xio_rows(lambda i, v: [v[0]] + [0.0] * 6))
put("random_motion.xio.csv", xio_rows(lambda i, v: [v[0]] + [rng.uniform(-800, 800) for _ in range(3)] +
                                      [rng.uniform(-6, 6) for _ in range(3)]))
# the kick's motion (5.6-7.1 s) over and over, the sensor never at rest
motion = [[float(x) for x in r.split(",")] for r in rows[560:710]]
put("never_rests.xio.csv", xio_rows(lambda i, v: [v[0]] + motion[i % len(motion)][1:]))
put("random_numbers.csv", "\n".join(",".join(f"{rng.uniform(-1e6, 1e6):.6g}" for _ in range(7))
                                    for _ in range(300)) + "\n")
put("gap_100s_in_rest.xio.csv", xio_rows(lambda i, v: [v[0] + (100.0 if i >= 300 else 0.0)] + v[1:]))
put("dropout_0.1s_in_kick.xio.csv", xio_rows(lambda i, v: None if 620 <= i < 630 else v))
put("last_time_1e308.xio.csv", xio_rows(lambda i, v: [1e308 if i == len(rows) - 1 else v[0]] + v[1:]))
put("time_backwards.xio.csv", xio_rows(lambda i, v: [v[0] - (0.5 if i == 200 else 0.0)] + v[1:]))
put("nan_field.xio.csv", xio.replace(rows[100], "1.00,nan,0,0,0,0,1", 1))
put("rate_100ghz.xio.csv", xio_rows(lambda i, v: [v[0] * 1e-9] + v[1:]))
put("binary.csv", bytes(rng.randrange(256) for _ in range(4096)), "wb")
# the paper's logger without its time column: the rate comes from --rate-hz (default 100 Hz)
put("hex_no_time.hex.txt", "".join(line.split(" ", 1)[1] + "\n" for line in hexlog.rstrip("\n").split("\n")))
put("all_saturated.hex.txt", "".join(f"{i / 100:.9f} 7FFF 7FFF 7FFF 7FFF 7FFF 7FFF\n" for i in range(600)))
put("long_field.xio.csv", header + "\n" + "1" * 200000 + ",0,0,0,0,0,1\n")

calib = {
    "kicktrack_calibration": 1, "model": "full",
    "accel": {"bias_mps2": [0.01, -0.02, 0.03], "scale": [1.0, 1.0, 1.0],
              "misalignment_t_yx_t_zx_t_zy": [0.0, 0.0, 0.0]},
    "gyro": {"bias_radps": [0.001, 0.0, -0.001]},
}
put("calibration_ok.json", json.dumps(calib, indent=2) + "\n")
put("calibration_trailing_garbage.json", json.dumps(calib, indent=2) + "\n}garbage\n")
put("calibration_1e400.json", json.dumps(calib, indent=2).replace("0.01", "1e400", 1) + "\n")
big = json.loads(json.dumps(calib))
big["accel"]["bias_mps2"] = [1e308, 0.0, 0.0]
put("calibration_bias_1e308.json", json.dumps(big, indent=2) + "\n")
big["accel"]["bias_mps2"] = [5 * 9.80665, 0.0, 0.0]
put("calibration_bias_5g.json", json.dumps(big, indent=2) + "\n")
os.makedirs(os.path.join(here, "kicks_1e400"), exist_ok=True)
put(os.path.join("kicks_1e400", "kicks.json"),
    '{"method": "smoothed", "sample_rate_hz": 1e400, "warnings": [], "kicks": []}\n')
put(os.path.join("kicks_1e400", "trajectory.csv"), "t_s,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps\n0,0,0,0,0,0,0\n")
