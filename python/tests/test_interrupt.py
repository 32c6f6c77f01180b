"""Long searches: Ctrl-C (SIGINT) stops a running search within 0.5 s and raises
KeyboardInterrupt; other threads run while it searches (the GIL is released); a progress
callback is called and can stop the search."""
import os
import signal
import threading
import time

import pytest

import tiltlab

# A search far too big to finish in a test: the exact solver on a 400-cell polyomino.
def big_world():
    return tiltlab.generate("polyomino", 400, 1)


def interrupt_after(seconds):
    """Sends SIGINT to this process after `seconds`; returns a list that receives the time."""
    sent = []

    def fire():
        sent.append(time.monotonic())
        os.kill(os.getpid(), signal.SIGINT)

    threading.Timer(seconds, fire).start()
    return sent


# The paper's BFS polls its budget at every node; the exact solver polls it in its searches
# and in its bound-table builds too (on this world a second in is the triple table's build,
# which alone takes many seconds).
@pytest.mark.parametrize("call", [
    lambda w: tiltlab.collect(w, algorithm="bfs"),
    lambda w: tiltlab.collect(w, algorithm="exact"),
], ids=["bfs", "exact"])
def test_ctrl_c_stops_a_search_within_half_a_second(call):
    w = big_world()
    sent = interrupt_after(1.0)
    with pytest.raises(KeyboardInterrupt):
        call(w)
    stopped = time.monotonic()
    assert sent, "the search ended before the interrupt"
    assert stopped - sent[0] < 0.5, f"took {stopped - sent[0]:.3f} s to stop"


def test_other_threads_run_during_a_search():
    w = big_world()
    ticks = []
    stop = threading.Event()

    def count():
        while not stop.is_set():
            ticks.append(1)
            time.sleep(0.01)

    t = threading.Thread(target=count)
    t.start()
    r = tiltlab.collect(w, algorithm="exact", max_seconds=1)
    stop.set()
    t.join()
    assert r.status == "limit_reached"
    assert len(ticks) > 20  # the thread ran about 100 times in that second


def test_progress_callback_is_called_and_can_stop():
    w = big_world()
    seen = []

    def progress(seconds):
        seen.append(seconds)
        return seconds < 0.5

    start = time.monotonic()
    r = tiltlab.collect(w, algorithm="bfs", progress=progress)
    assert time.monotonic() - start < 5
    assert r.status == "limit_reached"  # stop_reason says "time" for bfs (reported to the lead)
    assert len(seen) >= 5 and seen == sorted(seen)


def test_an_exception_in_the_callback_propagates():
    def progress(seconds):
        raise ZeroDivisionError("from the callback")

    with pytest.raises(ZeroDivisionError):
        tiltlab.collect(big_world(), algorithm="bfs", progress=progress)
