"""Every bad array raises kicktrack.InputError (a ValueError) naming what is
wrong; none crashes the interpreter. Awkward but valid arrays give a result."""
import numpy as np
import pytest

N = 400
RATE_HZ = 100.0


def still(n=N):
    """A still sensor, z up: t_s, accel_mps2, gyro_radps."""
    t = np.arange(n) / RATE_HZ
    accel = np.tile([0.0, 0.0, 9.80665], (n, 1))
    gyro = np.zeros((n, 3))
    return t, accel, gyro


def with_value(array, index, value):
    a = np.array(array, dtype=float)
    a[index] = value
    return a


def bad_cases():
    t, a, g = still()
    cases = {
        "t empty": (np.array([]), a, g),
        "all empty": (np.array([]), np.zeros((0, 3)), np.zeros((0, 3))),
        "one sample": (t[:1], a[:1], g[:1]),
        "t 2-D": (t[:, None], a, g),
        "t scalar": (np.float64(1.0), a, g),
        "accel 1-D": (t, a[:, 0], g),
        "accel (N, 2)": (t, a[:, :2], g),
        "accel (N, 4)": (t, np.hstack([a, a[:, :1]]), g),
        "accel transposed": (t, a.T, g),
        "accel (N, 3, 1)": (t, a[:, :, None], g),
        "gyro 0-d": (t, a, np.float64(0.0)),
        "accel short": (t, a[:-1], g),
        "gyro long": (t, a, np.vstack([g, g[:1]])),
        "t NaN": (with_value(t, 10, np.nan), a, g),
        "t inf": (with_value(t, -1, np.inf), a, g),
        "accel NaN": (t, with_value(a, (5, 1), np.nan), g),
        "gyro -inf": (t, a, with_value(g, (N - 1, 2), -np.inf)),
        "t backwards": (with_value(t, 200, 0.5), a, g),
        "t reversed": (t[::-1].copy(), a, g),
        "t all equal": (np.zeros(N), a, g),
        "accel 1e300": (t, with_value(a, (3, 0), 1e300), g),
        "accel in mg": (t, a * 1e5, g),
        "gyro in mdps": (t, a, with_value(g, (7, 2), 1e6)),
        "t strings": (t.astype(str), a, g),
        "accel complex": (t, a.astype(complex), g),
        "accel bool": (t, a.astype(bool), g),
        "accel object None": (t, np.array([[None] * 3] * N, dtype=object), g),
        "t datetime": (np.arange(N).astype("datetime64[ms]"), a, g),
        "t timedelta": (np.arange(N).astype("timedelta64[ms]"), a, g),
        "accel structured": (t, np.zeros(N, dtype=[("x", "f8"), ("y", "f8"), ("z", "f8")]), g),
        "t None": (None, a, g),
        "accel int scalar": (t, 5, g),
        "accel str": (t, "accel", g),
        "accel dict": (t, {"x": 1}, g),
        "accel ragged list": (t, [[0, 0, 9.8]] * (N - 1) + [[0, 0]], g),
        "gyro nested object": (t, a, np.array([np.zeros(3)] * (N - 1) + [None], dtype=object)),
    }
    return cases


@pytest.mark.parametrize("name", list(bad_cases()))
def test_bad_arrays_raise(kicktrack, name):
    t, a, g = bad_cases()[name]
    with pytest.raises(kicktrack.InputError) as err:
        kicktrack.analyze({"t_s": t, "accel_mps2": a, "gyro_radps": g})
    assert str(err.value), name
    with pytest.raises(kicktrack.InputError):
        kicktrack.Recording(t, a, g)


def test_messages_name_array_and_sample(kicktrack):
    t, a, g = still()
    with pytest.raises(kicktrack.InputError, match=r"accel_mps2\[5, 1\] is nan") as err:
        kicktrack.Recording(t, with_value(a, (5, 1), np.nan), g)
    assert err.value.sample == 5
    with pytest.raises(kicktrack.InputError, match=r"t_s\[200\] = 0.5 s is before t_s\[199\]"):
        kicktrack.Recording(with_value(t, 200, 0.5), a, g)
    with pytest.raises(kicktrack.InputError, match=r"transpose"):
        kicktrack.Recording(t, a.T, g)
    with pytest.raises(kicktrack.InputError, match="has 399 rows but t_s has 400"):
        kicktrack.Recording(t, a[:-1], g)


def test_bad_mappings_and_objects(kicktrack):
    t, a, g = still()
    with pytest.raises(kicktrack.InputError, match="gyro_radps"):
        kicktrack.analyze({"t_s": t, "accel_mps2": a})
    for bad in [None, 5, 3.5, [t, a, g], (t, a, g), object(), np.zeros((N, 7))]:
        with pytest.raises(TypeError):
            kicktrack.analyze(bad)
    with pytest.raises(kicktrack.InputError):
        kicktrack.analyze({"t_s": t, "accel_mps2": a, "gyro_radps": g}, rate_hz=-100)
    with pytest.raises(kicktrack.InputError):
        kicktrack.analyze({"t_s": t, "accel_mps2": a, "gyro_radps": g}, sample_timing="later")
    with pytest.raises(kicktrack.InputError):
        kicktrack.analyze({"t_s": t, "accel_mps2": a, "gyro_radps": g, "high_g_accel_mps2": a[:10]})


def test_layouts_that_are_fine(kicktrack):
    """Non-contiguous, Fortran-ordered, big-endian, float32 and integer arrays are the same samples."""
    t, a, g = still()
    a = a + np.random.default_rng(1).normal(0, 0.05, a.shape)
    reference = kicktrack.Recording(t, a, g)
    wide = np.zeros((N, 9))
    wide[:, 3:6] = a
    strided = np.zeros((2 * N, 3))
    strided[::2] = a
    variants = {
        "column slice": (t, wide[:, 3:6], g),
        "row stride": (t, strided[::2], g),
        "fortran": (t, np.asfortranarray(a), g),
        "big-endian": (t.astype(">f8"), a.astype(">f8"), g.astype(">f8")),
        "list": (list(t), a.tolist(), g.tolist()),
    }
    for name, (tv, av, gv) in variants.items():
        rec = kicktrack.Recording(tv, av, gv)
        np.testing.assert_array_equal(rec.accel_mps2, reference.accel_mps2, err_msg=name)
        np.testing.assert_array_equal(rec.t_s, reference.t_s, err_msg=name)
    as_float32 = kicktrack.Recording(t.astype(np.float32), a.astype(np.float32), g.astype(np.float32))
    np.testing.assert_allclose(as_float32.accel_mps2, a, rtol=1e-6)
    as_int = kicktrack.Recording(np.arange(N), np.tile([0, 0, 10], (N, 1)), np.zeros((N, 3), dtype=np.int16))
    assert as_int.t_s[-1] == N - 1  # integer seconds (1 Hz, the lowest rate the library takes)
    assert as_int.accel_mps2[0, 2] == 10.0


def awkward_cases():
    n = 800  # 8 s: the paper method takes gravity from the first 5 s
    t, a, g = still(n)
    rng = np.random.default_rng(7)
    return {
        "two samples": (t[:2], a[:2], g[:2]),
        "ten samples": (t[:10], a[:10], g[:10]),
        "free fall (no gravity)": (t, np.zeros((n, 3)), g),
        "upside down": (t, -a, g),
        "spinning": (t, a, np.tile([0.0, 0.0, 30.0], (n, 1))),
        "pure noise": (t, rng.normal(0, 50, (n, 3)), rng.normal(0, 10, (n, 3))),
        "repeated times": (np.repeat(t[::2], 2), a, g),
        "one big gap": (np.concatenate([t[: n // 2], t[n // 2:] + 1000.0]), a, g),
        "at full scale": (t, np.full((n, 3), 30 * 9.80665), np.full((n, 3), 4000 * np.pi / 180)),
        "huge times": (t + 1e9, a, g),
    }


@pytest.mark.parametrize("name", list(awkward_cases()))
@pytest.mark.parametrize("method", ["smoothed", "paper"])
def test_awkward_arrays_give_a_result_or_an_input_error(kicktrack, name, method):
    t, a, g = awkward_cases()[name]
    try:
        res = kicktrack.analyze({"t_s": t, "accel_mps2": a, "gyro_radps": g}, method=method)
    except kicktrack.InputError as err:
        assert str(err)
        return
    assert len(res) == len(t)
    assert res.kicks.shape[1] > 10
    # no result beyond physics printed as if true: a non-finite value is null in kicks.json, NaN here
    assert np.isfinite(res.trajectory["t_s"]).all()
