"""The GIL is released while the library works: another Python thread runs
meanwhile, and two analyses in two threads overlap. (How much wall time two
threads save is the machine's business: bench/, not a test.)"""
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


def test_calls_in_two_threads_overlap(kicktrack, session):
    """Two threads are inside analyze() at the same time for most of the run (with
    the GIL held, one call would wait for the other: no overlap at all)."""
    inside = [[], []]

    def timed(k):
        for _ in range(REPEATS):
            start = time.perf_counter()
            kicktrack.analyze(session)
            inside[k].append((start, time.perf_counter()))

    threads = [threading.Thread(target=timed, args=(k,)) for k in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    overlap = sum(max(0.0, min(a1, b1) - max(a0, b0)) for a0, a1 in inside[0] for b0, b1 in inside[1])
    busy = sum(b - a for a, b in inside[0])
    assert overlap > 0.5 * busy, (overlap, busy)
