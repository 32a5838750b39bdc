"""Sweeps and Monte Carlo runs that outgrow one machine, as chunks of cases on Dask.

A chunk of 10³–10⁴ launches is one task (Dask's overhead is about a millisecond a task, a
launch a tenth of one). Each chunk's result depends only on its cases (and, for Monte
Carlo, on the seed and the case indices), so a chunk lost with a killed worker is simply
computed again, and the result is identical to the local one, in the same order.

>>> from dask.distributed import Client, LocalCluster
>>> client = Client(LocalCluster(n_workers=2, threads_per_worker=1))
>>> table = launcher.dask.sweep(client, cases, chunk_size=5000)
"""

from __future__ import annotations

import json
import uuid
from typing import Any, Mapping, Optional

import pandas as pd

from . import (Cases, MonteCarloResult, _cases_frame, _native, _options, _sweep_chunk,
               _table, _uncertainty)

__all__ = ["sweep", "montecarlo"]


def _chunks(n: int, chunk_size: int):
    if int(chunk_size) < 1:
        raise ValueError(f"chunk_size must be at least 1 (got {chunk_size})")
    return [(a, min(a + int(chunk_size), n)) for a in range(0, n, int(chunk_size))]


def _join(texts: list) -> str:
    """CSV texts of consecutive chunks as one table: the first header, every row."""
    if not texts:
        return ""
    return texts[0] + "".join(t.split("\n", 1)[1] for t in texts[1:])


def sweep(client: Any, cases: Cases, chunk_size: int = 5000, model: str = "paper",
          **options: Any) -> pd.DataFrame:
    """:func:`launcher.sweep` on a Dask cluster: chunks of ``chunk_size`` cases as tasks.
    Returns the same DataFrame as the local sweep, in case order."""
    frame = _cases_frame(cases)
    opts = _options(model, **options)
    # Bad options fail here, before anything is sent.
    _native.parameters(opts)
    columns = [str(c) for c in frame.columns]
    values = frame.to_numpy(dtype=float).tolist()
    run = uuid.uuid4().hex[:8]
    futures = [
        client.submit(_sweep_chunk, opts, columns, values[a:b], a,
                      key=f"launcher-sweep-{run}-{a}", retries=2)
        for a, b in _chunks(len(values), chunk_size)
    ]
    if not futures:
        return _sweep_chunk(opts, columns, [], 0)
    return pd.concat(client.gather(futures), ignore_index=True)


def _montecarlo_chunk(opts: dict, dists: list, pairs: list, seed: int,
                      design: Optional[str], start: int, end: int) -> str:
    return _native.montecarlo_cases(opts, dists, pairs, seed, design, start, end)


def montecarlo(client: Any, distributions: Mapping[str, str], n: int = 1000, *,
               chunk_size: int = 5000, seed: int = 1, correlations: Any = None,
               importance: Optional[str] = None, failed_runs: str = "exclude",
               model: str = "paper", **options: Any) -> MonteCarloResult:
    """:func:`launcher.montecarlo` on a Dask cluster: cases ``[a, a + chunk_size)`` per task,
    each drawn from its own random stream, so the result equals the local run's."""
    if int(n) < 1:
        raise ValueError(f"n must be at least 1 (got {n})")
    opts = _options(model, **options)
    dists, pairs = _uncertainty(distributions, correlations)
    design = (_native.montecarlo_design(opts, dists, pairs, int(seed), importance)
              if importance else None)
    # Bad distributions fail here, before anything is sent.
    _native.montecarlo_cases(opts, dists, pairs, int(seed), design, 0, 0)
    run = uuid.uuid4().hex[:8]
    futures = [
        client.submit(_montecarlo_chunk, opts, dists, pairs, int(seed), design, a, b,
                      key=f"launcher-montecarlo-{run}-{a}", retries=2)
        for a, b in _chunks(int(n), chunk_size)
    ]
    text = _join(client.gather(futures))
    summary = _native.montecarlo_summary(opts, dists, pairs, int(seed), design, text, int(n),
                                         str(failed_runs))
    return MonteCarloResult(json.loads(summary), _table(text))
