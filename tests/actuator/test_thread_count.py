"""The parallel kernels give the same bits on 1 thread as on 2 (a SLURM job runs its sweep on the
CPUs it was given, a local run on the rule's threads: the artifacts must not differ)."""

import numba
import numpy as np
import pytest

from camless.actuator.nonlinear import NonlinearActuator
from camless.actuator.params import InnerLoop, load_table_3_1
from camless.actuator.simulate import SweepSettings, sine_records, sine_sweep
from camless.parallel import use_threads


@pytest.fixture(scope="module")
def model(repo):
    params = load_table_3_1(repo / "data/actuator/table_3_1.csv")
    return NonlinearActuator(params, InnerLoop(k_st=100.0, x_peq=2e-3), k_tanh=1000.0)


@pytest.fixture
def restore_threads():
    before = numba.get_num_threads()
    yield
    numba.set_num_threads(before)


def _runs(fn):
    out = {}
    for n in (1, 2):
        if use_threads(n) != n:
            pytest.skip("numba has fewer than 2 threads on this machine")
        assert numba.get_num_threads() == n
        out[n] = fn()
    return out


def test_use_threads_clamps_to_what_numba_has(restore_threads):
    assert use_threads(0) == 1 and numba.get_num_threads() == 1
    assert use_threads(10**6) == numba.config.NUMBA_NUM_THREADS


def test_sweep_bits_do_not_depend_on_the_thread_count(model, restore_threads):
    f = [5.0, 20.0, 45.0, 80.0, 120.0]
    runs = _runs(lambda: sine_sweep(model, f, [0.5e-3, 1.25e-3], SweepSettings()))
    for field in ("Y", "status", "periods", "steady_error"):
        a, b = np.asarray(getattr(runs[1], field)), np.asarray(getattr(runs[2], field))
        assert a.tobytes() == b.tobytes(), field


def test_record_bits_do_not_depend_on_the_thread_count(model, restore_threads):
    f = np.array([8.0, 30.0, 60.0])
    runs = _runs(lambda: sine_records(model, f, 1e-3, sample_rate_hz=10e3, substeps=4,
                                      settle_s=0.05, n_samples=400))
    assert len(runs[1].y) == f.size
    assert all(a.tobytes() == b.tobytes() for a, b in zip(runs[1].y, runs[2].y, strict=True))
    assert np.asarray(runs[1].status).tobytes() == np.asarray(runs[2].status).tobytes()
