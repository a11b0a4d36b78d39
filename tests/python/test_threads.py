"""The GIL is released while the library works: another Python thread runs
meanwhile, and two analyses in two threads overlap on a machine with 2 cores."""
import os
import threading
import time

import pytest


@pytest.fixture(scope="module")
def session(kicktrack):
    """A simulated session at 1 kHz (30 000 samples, 5 kicks)."""
    rec, _ = kicktrack.simulate(7, scenario="session", rate_hz=1000)
    return rec


REPEATS = 10  # analyses per thread: a few tenths of a second of work each


def work(kicktrack, rec):
    for _ in range(REPEATS):
        kicktrack.analyze(rec)


def test_python_runs_during_analysis(kicktrack, session):
    """While analyze() runs in a thread, the main thread keeps running Python:
    the longest pause between its loop iterations is far below the analysis time
    (it would be the whole analysis if the GIL were held)."""
    worker = threading.Thread(target=work, args=(kicktrack, session))
    stamps = []
    start = time.perf_counter()
    worker.start()
    while worker.is_alive():
        stamps.append(time.perf_counter())
    worker.join()
    duration = time.perf_counter() - start
    gaps = [b - a for a, b in zip(stamps, stamps[1:])]
    assert duration > 0.1, "the session is too short to tell"
    assert len(stamps) > 100
    assert max(gaps) < 0.5 * duration, (max(gaps), duration)


@pytest.mark.skipif((os.cpu_count() or 1) < 2, reason="needs 2 cores")
def test_two_threads_overlap(kicktrack, session):
    """Two analyses in two threads take clearly less wall time than one after the
    other (generous bound for a shared machine: below 0.8 x; best of 5 tries)."""
    ratios = []
    for _ in range(5):
        start = time.perf_counter()
        work(kicktrack, session)
        work(kicktrack, session)
        sequential = time.perf_counter() - start
        threads = [threading.Thread(target=work, args=(kicktrack, session)) for _ in range(2)]
        start = time.perf_counter()
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        parallel = time.perf_counter() - start
        ratios.append(parallel / sequential)
        if ratios[-1] < 0.8:
            break
    assert min(ratios) < 0.8, f"parallel / sequential wall time: {ratios}"
