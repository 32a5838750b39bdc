"""Sweeps and Monte Carlo on a Dask LocalCluster: identical to the local result, in order,
even when a worker is killed mid-sweep."""

import os
import signal
import threading
import time

import pandas as pd
import pytest

import launcher
import launcher.dask

distributed = pytest.importorskip("dask.distributed")


@pytest.fixture(scope="module")
def client():
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                       dashboard_address=None)
    with distributed.Client(cluster) as c:
        yield c
    cluster.close()


def cases(n):
    return pd.DataFrame({
        "rocket_mass": [250.0 + 400.0 * i / max(n - 1, 1) for i in range(n)],
        "friction": [0.02 + 0.06 * ((7 * i) % n) / n for i in range(n)],
    })


def test_a_dask_sweep_equals_the_local_one(client):
    table = cases(900)
    pd.testing.assert_frame_equal(launcher.dask.sweep(client, table, chunk_size=200),
                                  launcher.sweep(table))


def test_a_dask_montecarlo_equals_the_local_one(client):
    dists = {"ground_stiffness": "lognormal(2e7,0.5)", "thrust_scale": "normal(1,0.05)"}
    local = launcher.montecarlo(dists, 700, seed=9)
    remote = launcher.dask.montecarlo(client, dists, 700, seed=9, chunk_size=150)
    assert remote.summary == local.summary
    pd.testing.assert_frame_equal(remote.cases, local.cases)


def test_a_killed_worker_loses_nothing(client):
    table = cases(24000)
    expected = launcher.sweep(table)
    result = {}
    sweep = threading.Thread(target=lambda: result.update(
        table=launcher.dask.sweep(client, table, chunk_size=500)))
    sweep.start()
    # Kill one worker's process once the sweep is under way (its nanny starts a new one).
    deadline = time.time() + 60
    while not client.processing() or not any(client.processing().values()):
        assert time.time() < deadline, "the sweep never started"
        time.sleep(0.02)
    time.sleep(0.3)
    pids = client.run(os.getpid)
    victim = sorted(pids)[0]
    os.kill(pids[victim], signal.SIGKILL)
    sweep.join(timeout=300)
    assert not sweep.is_alive(), "the sweep did not finish after the kill"
    assert pids[victim] not in client.run(os.getpid).values(), "the worker was not killed"
    pd.testing.assert_frame_equal(result["table"], expected)
    assert list(result["table"]["case"]) == list(range(24000))
