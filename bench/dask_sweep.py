"""A sweep of N launches (default 10^6) on a two-worker Dask LocalCluster, against the same
sweep in one process (launcher.sweep), timed side by side.

    python bench/dask_sweep.py [N] [CHUNK]
"""

import sys
import time

import numpy as np
import pandas as pd

import launcher
import launcher.dask
from dask.distributed import Client, LocalCluster


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 1_000_000
    chunk = int(sys.argv[2]) if len(sys.argv) > 2 else 10_000
    cases = pd.DataFrame({"rocket_mass": np.linspace(274.0, 600.0, n)})
    with LocalCluster(n_workers=2, threads_per_worker=1, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        start = time.perf_counter()
        remote = launcher.dask.sweep(client, cases, chunk_size=chunk)
        dask_s = time.perf_counter() - start
    start = time.perf_counter()
    local = launcher.sweep(cases)
    local_s = time.perf_counter() - start
    pd.testing.assert_frame_equal(remote, local)
    print(f"{n} launches, chunks of {chunk}: Dask LocalCluster (2 workers) {dask_s:.1f} s, "
          f"one process {local_s:.1f} s, ratio {dask_s / local_s:.2f}; results identical")


if __name__ == "__main__":
    main()
