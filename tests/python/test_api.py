"""The module's API: recordings, zero-copy results, settings by the command
line's names validated by the library, errors with their place, simulate."""
import json
import re

import numpy as np
import pytest

from conftest import EXAMPLE, cli_error, run_cli


def test_read_example(kicktrack, example_recording):
    rec = kicktrack.read(example_recording)
    assert rec.format == "icm20649-hex"
    assert rec.rate_hz == pytest.approx(100.0)
    n = len(rec)
    assert rec.t_s.shape == (n,) and rec.accel_mps2.shape == (n, 3) and rec.gyro_radps.shape == (n, 3)
    # the sensor is still at the start: |a| about 1 g
    assert np.linalg.norm(rec.accel_mps2[:50], axis=1).mean() == pytest.approx(9.81, abs=0.3)
    # the ±30 g setting: 1024 LSB/g, full scale 32767 LSB (io/hex_codec.hpp)
    assert rec.accel_full_scale_mps2 == pytest.approx(32767 / 1024 * 9.80665, rel=1e-6)
    frame = rec.to_pandas()
    assert list(frame.columns) == ["t_s", "ax_mps2", "ay_mps2", "az_mps2", "gx_radps", "gy_radps", "gz_radps"]


def test_zero_copy_views(kicktrack, example_recording):
    rec = kicktrack.read(example_recording)
    res = kicktrack.analyze(rec)
    for owner, name in [(rec, "t_s"), (rec, "accel_mps2"), (rec, "gyro_radps"), (res, "trajectory"), (res, "t_s"),
                        (res, "p_world_m"), (res, "v_world_mps"), (res, "stationary"), (res, "saturated"),
                        (res, "speed_sigma_mps"), (res, "attitude")]:
        a, b = getattr(owner, name), getattr(owner, name)
        assert a.base is owner, name
        assert np.shares_memory(a, b), f"{name}: each access must view the same memory"
        assert not a.flags.writeable, name
    assert list(res.trajectory.dtype.names) == ["t_s", "x_m", "y_m", "z_m", "vx_mps", "vy_mps", "vz_mps"]
    assert list(res.attitude.dtype.names) == ["qw", "qx", "qy", "qz"]
    q = res.attitude
    norms = q["qw"] ** 2 + q["qx"] ** 2 + q["qy"] ** 2 + q["qz"] ** 2
    np.testing.assert_allclose(norms, 1.0, atol=1e-9)
    np.testing.assert_array_equal(res.trajectory["x_m"], res.p_world_m[:, 0])
    # the views keep their owner alive
    traj = kicktrack.analyze(rec).trajectory
    import gc

    gc.collect()
    assert np.isfinite(traj["z_m"]).all()
    frame = res.to_pandas()
    assert list(frame.columns) == list(res.trajectory.dtype.names) and len(frame) == len(rec)


def test_masks_and_kicks(kicktrack, example_recording, example_truth):
    res = kicktrack.analyze(example_recording)
    assert res.stationary.dtype == np.uint8 and res.saturated.dtype == np.uint8
    assert res.stationary[:50].all(), "the example starts at rest"
    kicks = res.kicks
    assert len(kicks) == 1
    assert kicks.peak_speed_mps.dtype == np.float64 and kicks.saturated_samples.dtype == np.int64
    truth = example_truth["kicks"][0]
    # the example's README: the smoothed method within a few percent of the truth
    assert kicks.peak_speed_mps[0] == pytest.approx(truth["peak_speed_mps"], rel=0.1)


def test_paper_method_has_no_sigma_or_attitude_by_default(kicktrack, example_recording):
    res = kicktrack.analyze(example_recording, method="paper")
    assert res.method == "paper" and res.attitude is None and res.speed_sigma_mps is None
    assert res.kicks.peak_speed_sigma_mps.isna().all()
    assert kicktrack.analyze(example_recording, method="paper", attitude=True).attitude is not None


# settings without a check of the command-line parser itself: the library's validate() judges them
SETTING_ERRORS = [
    ("kick_min_peak_speed_mps", -1, "--kick-min-peak-speed-mps"),
    ("kick_min_backswing_height_m", float("nan"), "--kick-min-backswing-height-m"),
    ("smoothed_level_ground_sigma_m", -0.5, "--smoothed-level-ground-sigma-m"),
    ("paper_gravity_window_s", 0, "--paper-gravity-window-s"),
    ("paper_reset_samples", -3, "--paper-reset-samples"),
    ("paper_velocity_threshold_mps", -1, "--paper-velocity-threshold-mps"),
]


@pytest.mark.parametrize("name, value, option", SETTING_ERRORS)
def test_bad_setting_same_message_as_cli(kicktrack, tmp_path, example_recording, name, value, option):
    message = cli_error("analyze", example_recording, "--out", tmp_path / "out", f"{option}={value}", status=2)
    with pytest.raises(kicktrack.InputError) as err:
        kicktrack.analyze(example_recording, **{name: value})
    assert str(err.value) == message
    assert isinstance(err.value, ValueError)


def test_bad_reader_option_same_message_as_cli(kicktrack, tmp_path, example_recording):
    message = cli_error("analyze", example_recording, "--out", tmp_path / "out", "--accel-range-g", "12")
    with pytest.raises(kicktrack.InputError) as err:
        kicktrack.read(example_recording, accel_range_g=12)
    assert str(err.value) == message


def test_malformed_file_names_file_and_line(kicktrack, tmp_path):
    bad = tmp_path / "bad.csv"
    rows = ["t,ax,ay,az,gx,gy,gz"] + [f"{k * 0.01:.2f},0,0,1,0,0,0" for k in range(5)] + ["0.05,0,zero,1,0,0,0"]
    bad.write_text("\n".join(rows) + "\n")
    message = cli_error("analyze", bad, "--out", tmp_path / "out", status=1)
    with pytest.raises(kicktrack.InputError) as err:
        kicktrack.read(bad)
    assert str(err.value) == message
    assert err.value.file == str(bad) and err.value.line == 7 and err.value.sample is None


def test_missing_file(kicktrack, tmp_path):
    with pytest.raises(kicktrack.InputError) as err:
        kicktrack.analyze(str(tmp_path / "none.csv"))
    assert err.value.file == str(tmp_path / "none.csv")


def test_unknown_and_mistyped_keywords(kicktrack, example_recording):
    with pytest.raises(TypeError, match="kick_min_speed"):
        kicktrack.analyze(example_recording, kick_min_speed=3)
    with pytest.raises(TypeError, match="columns"):  # a file option, not for arrays
        kicktrack.Recording([0, 0.01], [[0, 0, 9.8]] * 2, [[0, 0, 0]] * 2, columns="t,ax")
    for name, value in [("kick_min_peak_speed_mps", "fast"), ("attitude", 1), ("paper_reset_samples", 1.5),
                        ("frame", "side"), ("paper_deadband_mode", "both"), ("format", "xls"), ("method", None)]:
        with pytest.raises((kicktrack.InputError, TypeError)):
            kicktrack.analyze(example_recording, **{name: value})
    with pytest.raises(kicktrack.InputError, match="unknown method"):
        kicktrack.analyze(example_recording, method="magic")


def cli_option_names(verb):
    """The long options `kicktrack VERB --help` lists."""
    text = run_cli(verb, "--help").stdout
    return sorted(set(re.findall(r"(?<![\w-])--([a-z][a-z0-9-]+)", text)))


# command-line options that have no keyword: output folder, printing, parallel files, report
CLI_ONLY = {"help", "out", "quiet", "jobs", "report", "signals", "method"}


@pytest.mark.parametrize("verb, call", [("analyze", "analyze"), ("calibrate", "calibrate")])
def test_every_cli_option_is_a_keyword(kicktrack, example_recording, verb, call):
    """Each option of the command line is a keyword of the same name (a bad value
    is then an InputError, an unknown name would be a TypeError)."""
    names = [n for n in cli_option_names(verb) if n not in CLI_ONLY and n not in {"model", "gyro-model", "min-pose-s"}]
    assert len(names) >= 10
    for name in names:
        keyword = name.replace("-", "_")
        with pytest.raises(kicktrack.InputError):
            getattr(kicktrack, call)(example_recording, **{keyword: object()})


def test_docstrings(kicktrack):
    for f in [kicktrack.read, kicktrack.analyze, kicktrack.simulate, kicktrack.calibrate, kicktrack.validate]:
        assert len(f.__doc__) > 200, f.__name__
    assert "trajectory.csv" in kicktrack.Result.trajectory.__doc__
    assert "kicks.json" in kicktrack.Result.kicks.__doc__


def test_simulate_is_the_bundled_example(kicktrack, example_truth):
    """The example is `kicktrack simulate --seed 104 --scenario paper`: same truth, same samples."""
    rec, truth = kicktrack.simulate(104, scenario="paper")
    assert truth.method == "truth"
    assert json.loads(truth.kicks_json()) == example_truth
    assert len(truth.kicks) == 1
    assert truth.kicks.peak_speed_mps[0] == example_truth["kicks"][0]["peak_speed_mps"]
    from_file = kicktrack.read(str(EXAMPLE / "recording.xio.csv"))
    assert len(rec) == len(from_file)
    np.testing.assert_allclose(rec.t_s, from_file.t_s, atol=1e-6)
    np.testing.assert_allclose(rec.accel_mps2, from_file.accel_mps2, atol=1e-3)
    res = kicktrack.analyze(rec)
    assert len(res.kicks) == 1
    assert abs(res.kicks.peak_speed_mps[0] - truth.kicks.peak_speed_mps[0]) < 0.1 * truth.kicks.peak_speed_mps[0]


def test_simulate_errors(kicktrack):
    with pytest.raises(kicktrack.InputError, match="scenario"):
        kicktrack.simulate(1, scenario="moon")
    with pytest.raises(kicktrack.InputError):
        kicktrack.simulate(1, accel_range_g=12)
    with pytest.raises(TypeError):
        kicktrack.simulate(-1)


def test_stub_matches_module(kicktrack):
    """python/kicktrack.pyi declares every public name of the module and its classes, and no other."""
    import ast

    from conftest import SOURCE_DIR

    tree = ast.parse((SOURCE_DIR / "python" / "kicktrack.pyi").read_text())
    declared = {}
    for node in tree.body:
        if isinstance(node, ast.ClassDef):
            functions = {n.name for n in node.body if isinstance(n, ast.FunctionDef)}
            attributes = {n.target.id for n in node.body if isinstance(n, ast.AnnAssign)}
            declared[node.name] = functions | attributes
        elif isinstance(node, ast.FunctionDef):
            declared[node.name] = None
    public = {n for n in dir(kicktrack) if not n.startswith("_")}
    assert public == set(declared), public ^ set(declared)
    for name, members in declared.items():
        if members is None:
            continue
        cls = getattr(kicktrack, name)
        own = {n for n in vars(cls) if not n.startswith("_")}
        if issubclass(cls, BaseException):
            own = {"file", "line", "sample"}  # set on each instance
        assert own == {m for m in members if not m.startswith("_")}, (name, own ^ members)
