"""kicktrack.analyze gives what `kicktrack analyze` writes: kicks.json to the
byte, trajectory.csv to its printed precision, on the bundled example and a
real recording."""
import json

import numpy as np
import pytest

from conftest import EXAMPLE, REAL_WALK, cli_analysis

# decimals of trajectory.csv's columns (io/write_results.cpp)
TRAJECTORY_DECIMALS = [6, 6, 6, 6, 5, 5, 5]

CASES = [
    pytest.param(EXAMPLE / "recording.hex.txt", "smoothed", {}, [], id="example-smoothed"),
    pytest.param(EXAMPLE / "recording.hex.txt", "paper", {}, [], id="example-paper"),
    pytest.param(EXAMPLE / "recording.xio.csv", "smoothed", {"frame": "kick"}, ["--frame", "kick"], id="example-xio-kick-frame"),
    pytest.param(REAL_WALK, "smoothed", {}, [], id="real-short-walk"),
    pytest.param(REAL_WALK, "paper", {"kick_min_peak_speed_mps": 3.0}, ["--kick-min-peak-speed-mps", "3"],
                 id="real-short-walk-paper"),
]


def assert_trajectory_equal(result, csv):
    traj = result.trajectory
    assert traj.shape == (csv.shape[0],)
    for column, (name, decimals) in enumerate(zip(traj.dtype.names, TRAJECTORY_DECIMALS)):
        printed = csv[:, column]
        # the file rounds to `decimals`: the value must round to what was printed
        tolerance = 0.5 * 10.0 ** -decimals * (1 + 1e-9) + 1e-12 * np.abs(printed)
        worst = np.max(np.abs(traj[name] - printed))
        assert worst <= tolerance.max(), f"{name}: {worst} off the printed value"


@pytest.mark.parametrize("path, method, settings, options", CASES)
def test_analyze_equals_cli(kicktrack, tmp_path, path, method, settings, options):
    text, csv = cli_analysis(tmp_path, path, "--method", method, *options)
    result = kicktrack.analyze(str(path), method=method, **settings)
    assert result.kicks_json() == text
    assert_trajectory_equal(result, csv)

    written = json.loads(text)
    assert result.warnings == written["warnings"]
    frame = result.kicks
    assert list(frame.columns) == list(written["kicks"][0].keys()) if written["kicks"] else len(frame) == 0
    assert len(frame) == len(written["kicks"])
    for row, kick in zip(frame.to_dict("records"), written["kicks"]):
        for name, value in kick.items():
            if value is None:
                assert np.isnan(row[name]), name
            else:
                assert row[name] == value, name


def test_recording_object_equals_path(kicktrack, example_recording):
    """analyze(read(path)) is analyze(path); the Recording is not consumed."""
    rec = kicktrack.read(example_recording)
    first = kicktrack.analyze(rec)
    second = kicktrack.analyze(rec)
    assert first.kicks_json() == kicktrack.analyze(example_recording).kicks_json() == second.kicks_json()


def test_arrays_equal_recording(kicktrack, example_recording):
    """The same samples as arrays give the same trajectory and kicks as the file."""
    rec = kicktrack.read(example_recording)
    from_file = kicktrack.analyze(rec)
    arrays = {"t_s": np.array(rec.t_s), "accel_mps2": np.array(rec.accel_mps2), "gyro_radps": np.array(rec.gyro_radps)}
    # the hex format's range and timing, which arrays do not carry
    from_arrays = kicktrack.analyze(arrays, accel_range_g=30, gyro_range_dps=4000, sample_timing="interval-end")
    np.testing.assert_array_equal(from_arrays.trajectory, from_file.trajectory)
    assert json.loads(from_arrays.kicks_json())["kicks"] == json.loads(from_file.kicks_json())["kicks"]


def test_write_equals_cli(kicktrack, tmp_path, example_recording):
    """Result.write gives the folder of `kicktrack analyze --signals --attitude`."""
    cli_analysis(tmp_path, example_recording, "--signals", "--attitude")
    kicktrack.analyze(example_recording, attitude=True).write(tmp_path / "py", attitude=True, signals=True)
    for name in ["kicks.json", "trajectory.csv", "attitude.csv", "signals.csv"]:
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes(), name
