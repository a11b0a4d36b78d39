"""kicktrack.calibrate and kicktrack.validate give what `kicktrack calibrate`
and `kicktrack validate` write, on simulated inputs made by the command line."""
import json

import numpy as np
import pytest

from conftest import run_cli


@pytest.fixture(scope="module")
def calibration_recording(tmp_path_factory):
    out = tmp_path_factory.mktemp("calibration")
    run_cli("simulate", "--scenario", "calibration", "--seed", 5, "--out", out, "--quiet")
    return out / "calibration-5" / "recording.hex.txt"


def test_calibrate_equals_cli(kicktrack, tmp_path, calibration_recording, example_recording):
    run_cli("calibrate", calibration_recording, "--out", tmp_path / "cal.json", "--quiet")
    cal = kicktrack.calibrate(str(calibration_recording))
    assert cal.to_dict() == json.loads((tmp_path / "cal.json").read_text())
    cal.write(tmp_path / "py.json")
    assert (tmp_path / "py.json").read_text() == (tmp_path / "cal.json").read_text()
    loaded = kicktrack.Calibration.load(tmp_path / "cal.json")  # the parameters; the file's diagnostics are not read
    assert loaded.to_dict()["accel"] == cal.to_dict()["accel"]

    # analyze with it: a file or the object, as `analyze --calibration FILE.json`
    run_cli("analyze", example_recording, "--calibration", tmp_path / "cal.json", "--out", tmp_path / "a", "-q")
    expected = (tmp_path / "a" / "kicks.json").read_text()
    assert kicktrack.analyze(example_recording, calibration=tmp_path / "cal.json").kicks_json() == expected
    assert kicktrack.analyze(example_recording, calibration=cal).kicks_json() == expected
    rec = kicktrack.read(calibration_recording)
    assert kicktrack.calibrate(rec, model="paper", gyro_model="bias").model == "paper"


def test_calibration_errors(kicktrack, tmp_path, example_recording, calibration_recording):
    with pytest.raises(kicktrack.InputError):  # a kick is no set of still poses
        kicktrack.calibrate(example_recording)
    with pytest.raises(kicktrack.InputError, match="model"):
        kicktrack.calibrate(calibration_recording, model="sphere")
    with pytest.raises(kicktrack.InputError):
        kicktrack.calibrate(calibration_recording, min_pose_s=-1)
    (tmp_path / "bad.json").write_text("{\"model\": 3}")
    with pytest.raises(kicktrack.InputError) as err:
        kicktrack.analyze(example_recording, calibration=str(tmp_path / "bad.json"))
    assert str(tmp_path / "bad.json") in str(err.value)


@pytest.fixture(scope="module")
def filmed_kick(tmp_path_factory):
    """`kicktrack simulate --video`: the kick and the Tracker exports of two cameras; its CLI analysis and validation."""
    out = tmp_path_factory.mktemp("video")
    run_cli("simulate", "--seed", 104, "--video", "--out", out, "--quiet")
    kick = out / "kick-104"
    run_cli("analyze", kick / "recording.hex.txt", "--out", out / "analysis", "-q")
    run_cli("validate", "--imu", out / "analysis", "--side", kick / "side.txt", "--front", kick / "front.txt",
            "--out", out / "validation")
    return kick, out / "analysis", json.loads((out / "validation" / "validation.json").read_text())


def test_validate_equals_cli(kicktrack, filmed_kick):
    kick, analysis, expected = filmed_kick
    got = kicktrack.validate(str(analysis), kick / "side.txt", kick / "front.txt")
    aligned = got.pop("aligned")
    assert got == expected
    import pandas as pd

    written = pd.read_csv(analysis.parent / "validation" / "aligned.csv")
    assert list(aligned.columns) == list(written.columns) and len(aligned) > 10
    np.testing.assert_array_equal(aligned.to_numpy(), written.to_numpy())

    # a Result in memory: written and read back as the command line does, so the same numbers
    res = kicktrack.analyze(str(kick / "recording.hex.txt"))
    in_memory = kicktrack.validate(res, kick / "side.txt", kick / "front.txt")
    np.testing.assert_array_equal(in_memory.pop("aligned").to_numpy(), aligned.to_numpy())
    assert json.dumps(in_memory).replace('"(in memory)"', json.dumps(str(analysis))) == json.dumps(expected)


def test_validate_errors(kicktrack, filmed_kick):
    kick, analysis, _ = filmed_kick
    with pytest.raises(kicktrack.InputError):
        kicktrack.validate(str(analysis), kick / "side.txt", kick / "front.txt", time_align="guess")
    with pytest.raises(kicktrack.InputError):
        kicktrack.validate(str(analysis), kick / "side.txt", kick / "front.txt", min_correlation=2.0)
    with pytest.raises(kicktrack.InputError) as err:
        kicktrack.validate(str(analysis), kick / "missing.txt", kick / "front.txt")
    assert err.value.file.endswith("missing.txt")
    with pytest.raises(TypeError):
        kicktrack.validate(str(analysis), kick / "side.txt", kick / "front.txt", side_axis="+x,+z")
