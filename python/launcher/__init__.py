"""Dynamic stability of rocket launchers, from symbolically derived equations of motion.

The numbers come from the same Rust library as the ``launcher`` command line, so a result
here and the CLI's result for the same case are the same numbers. Every function takes the
launcher's keys as keyword arguments (``rocket_mass=450``, ``ground_stiffness=1e7``; see
:func:`params`), a model (``"paper"``, ``"complete"``, ``"one-dof"``, see :func:`models`)
and the solver's settings; bad input raises :class:`ValueError` with the CLI's message.

>>> import launcher
>>> launch = launcher.simulate(rocket_mass=300)
>>> launch.summary["exit_time_s"]          # the CLI's JSON keys
>>> launch.series.plot(x="t_s", y="xi3_m")  # the CLI's CSV columns
"""

from __future__ import annotations

import io
import json
import os
from dataclasses import dataclass
from typing import Any, Iterable, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import pandas as pd

from . import _native

__version__ = _native.__version__

__all__ = [
    "Launch",
    "MonteCarloResult",
    "fit",
    "identify",
    "limit",
    "models",
    "modes",
    "montecarlo",
    "parameters",
    "params",
    "salvo",
    "Salvo",
    "sensitivity",
    "simulate",
    "sweep",
    "verify",
]

ThrustTable = Union[str, "os.PathLike[str]", pd.DataFrame, np.ndarray, Sequence[Sequence[float]], None]
Cases = Union[pd.DataFrame, Iterable[Mapping[str, float]]]


def _thrust_csv(table: ThrustTable) -> Optional[str]:
    """A thrust table as the CSV text the library reads: a path, or (t [s], F [N]) rows."""
    if table is None:
        return None
    if isinstance(table, (str, os.PathLike)):
        try:
            with open(table, encoding="utf-8") as f:
                return f.read()
        except OSError as e:
            raise ValueError(f"thrust_table: {e}") from None
    rows = np.asarray(table.to_numpy() if isinstance(table, pd.DataFrame) else table, dtype=float)
    if rows.ndim != 2 or rows.shape[1] != 2:
        raise ValueError(f"thrust_table: expected rows of (t [s], F [N]), got shape {rows.shape}")
    return "t_s,thrust_n\n" + "".join(f"{t!r},{f!r}\n" for t, f in rows.tolist())


def _options(model: str = "paper", *, thrust_table: ThrustTable = None, **keywords: Any) -> dict:
    """A call's options for the library: the model, the thrust table's text, and every other
    keyword by name, each a solver option (``solver_options()``) or a key of the case."""
    return {
        "model": str(model),
        "thrust_csv": _thrust_csv(thrust_table),
        "keywords": [(k, v) for k, v in keywords.items() if v is not None],
    }


def solver_options() -> list:
    """The keywords that set the solver rather than a key of the case."""
    return list(_native.solver_options())


def _table(text: str) -> pd.DataFrame:
    """A table of the library's CSV: verdicts as nullable booleans, an empty error as ''."""
    frame = pd.read_csv(io.StringIO(text), keep_default_na=False, na_values=[""])
    flags = tuple(_native.flags())
    # Numbers as float64 whatever a chunk holds (a column of whole numbers reads as int).
    for column in frame.columns:
        if column not in flags and column not in ("case", "error"):
            frame[column] = frame[column].astype(float)
    for column in flags:
        if column in frame:
            frame[column] = frame[column].map({True: True, False: False, "true": True,
                                               "false": False}).astype("boolean")
    if "error" in frame:
        errors = frame["error"].astype(object)
        frame["error"] = errors.where(errors.notna(), "").astype(str)
    return frame


@dataclass
class Launch:
    """One launch: ``summary`` (the CLI's JSON summary as a dict) and ``series`` (the
    CLI's ``series.csv`` as a DataFrame, one row per output step)."""

    summary: dict
    series: pd.DataFrame

    def __repr__(self) -> str:
        s = self.summary
        return (f"Launch(model={s['model']!r}, exit_time_s={s['exit_time_s']}, "
                f"stable={s['stable']}, ramp_within_allowable={s['ramp_within_allowable']}, "
                f"series={len(self.series)} rows)")


def simulate(
    model: str = "paper",
    *,
    thrust_table: ThrustTable = None,
    rtol: Optional[float] = None,
    atol: Optional[float] = None,
    output_step: Optional[float] = 1e-4,
    **params: Any,
) -> Launch:
    """Simulate one launch and judge its stability.

    ``thrust_table``: a CSV file of t [s], F [N] or an array of such rows (replaces the
    paper's fit). ``output_step``: the series' time step [s] (None: no series). Other
    keywords: ``ramp_modes``, ``t_max``, ``contact`` ("bilateral" or "unilateral"),
    ``after_lift_off`` ("continue" or "stop"), ``allow_implausible``, ``after_exit`` (follow
    the free launcher this long after the exit [s], until it settles; ``settle_margin``), and
    any key of :func:`params`.
    """
    options = _options(model, thrust_table=thrust_table, rtol=rtol, atol=atol, **params)
    summary, columns, rows = _native.simulate_case(options, output_step)
    return Launch(json.loads(summary), pd.DataFrame(rows, columns=columns))


def _cases_frame(cases: Cases) -> pd.DataFrame:
    frame = cases if isinstance(cases, pd.DataFrame) else pd.DataFrame(list(cases))
    for column in frame.columns:
        if not pd.api.types.is_numeric_dtype(frame[column]):
            raise ValueError(f"parameter `{column}`: the cases' values must be numbers")
    return frame


def _sweep_chunk(options: dict, columns: list, values: list, first_index: int) -> pd.DataFrame:
    """Launch one chunk of cases (a Dask task calls this on a worker)."""
    return _table(_native.sweep_cases(options, columns, values, first_index))


def sweep(cases: Cases, model: str = "paper", **options: Any) -> pd.DataFrame:
    """Launch every case, in parallel in Rust with the GIL released.

    ``cases``: a DataFrame or a list of dicts, one case per row, columns named by keys (a
    missing value keeps the base value). ``options``: as for :func:`simulate` (keys given
    here set the base case). Returns the CLI's ``summary.csv`` as a DataFrame: ``case``,
    the case's columns, every summary quantity and verdict, and ``error`` ('' when the
    launch ran).
    """
    frame = _cases_frame(cases)
    opts = _options(model, **options)
    values = frame.to_numpy(dtype=float).tolist()
    return _sweep_chunk(opts, [str(c) for c in frame.columns], values, 0)


def models() -> pd.DataFrame:
    """The generated models: name, family, variant, coordinates, title."""
    return pd.DataFrame(json.loads(_native.models()))


def parameters(model: str = "paper", **options: Any) -> pd.DataFrame:
    """Every key of a model: key, value (for the case given), unit, description, and whether
    it is derived from other keys."""
    return pd.DataFrame(json.loads(_native.parameters(_options(model, **options))))


def params(model: str = "paper", **options: Any) -> dict:
    """The values of every key of a model, ``{key: value}``, for the case given."""
    return {row["key"]: row["value"] for row in json.loads(_native.parameters(_options(model, **options)))}


def modes(
    model: str = "paper",
    *,
    at_travel: Optional[float] = None,
    travel_scan: Optional[int] = None,
    **options: Any,
) -> dict:
    """Natural frequencies, mode shapes and damping ratios about the static state with the
    rocket held at ``at_travel`` [m] (the CLI's ``modes --json``)."""
    return json.loads(_native.modes(_options(model, **options), at_travel, travel_scan))


def identify(
    record: Any,
    *,
    channels: Optional[Sequence[str]] = None,
    start: Optional[float] = None,
    end: Optional[float] = None,
    order: Optional[int] = None,
) -> dict:
    """The natural frequencies and damping ratios in a record of free motion, by the
    eigensystem realisation algorithm (the CLI's ``identify --json``). ``record``: a DataFrame
    (or a mapping of column to values) with ``t_s`` and the channels, evenly sampled, e.g. a
    salvo's ``series``; ``channels`` the columns to use (default all); ``start``/``end`` the
    span [s]; ``order`` the realisation's order (default where the singular values drop most)."""
    names = list(record.columns if hasattr(record, "columns") else record.keys())
    if "t_s" not in names:
        raise ValueError(f"the record has no t_s column (it has {', '.join(map(str, names))})")
    columns = [(str(k), [float(x) for x in record[k]]) for k in names if k != "t_s"]
    t = [float(x) for x in record["t_s"]]
    return json.loads(_native.identify(t, columns, list(channels or []), start, end, order))


def fit(
    record: Any,
    keys: Sequence[str],
    *,
    channels: Optional[Sequence[str]] = None,
    weights: Optional[dict] = None,
    start: Optional[float] = None,
    end: Optional[float] = None,
    max_iterations: int = 100,
    model: str = "paper",
    **options: Any,
) -> dict:
    """Fit ``keys`` of a case to a measured record (the CLI's ``fit --json``: ``estimates``,
    ``std_errors``, ``ci95``, ``correlation``, ``condition_number``, ``unidentifiable``,
    ``residual_rms``, ``iterations``, ``launches``, and ``channels`` with each channel's
    noise, residual autocorrelation and verdict). ``record``: a DataFrame (or a mapping of
    column to values) with ``t_s`` (time from ignition) and channels named as the series'
    columns; ``channels`` the columns to fit (default all); ``weights`` ``{channel: 1/noise
    deviation}`` for channels whose noise is known; ``start``/``end`` the span [s]; the other
    keywords set the starting case as ``simulate`` takes them."""
    names = list(record.columns if hasattr(record, "columns") else record.keys())
    if "t_s" not in names:
        raise ValueError(f"the record has no t_s column (it has {', '.join(map(str, names))})")
    chosen = list(channels) if channels else [k for k in names if k != "t_s"]
    for c in chosen:
        if c not in names:
            raise ValueError(f"channel {c}: the record has no such column (it has {', '.join(map(str, names))})")
    columns = [(str(k), [float(x) for x in record[k]]) for k in chosen]
    t = [float(x) for x in record["t_s"]]
    pairs = [(str(k), float(v)) for k, v in (weights or {}).items()]
    return json.loads(_native.fit(_options(model, **options), t, columns, list(keys), pairs,
                                  start, end, int(max_iterations)))


def sensitivity(model: str = "paper", **options: Any) -> dict:
    """The exact derivative of every outcome with respect to every key (the CLI's
    ``sensitivity --json``: ``parameters``, ``outcomes``, ``derivatives``, ``elasticities``)."""
    return json.loads(_native.sensitivity(_options(model, **options)))


def verify(model: str = "paper", **options: Any) -> dict:
    """The launch again at a tolerance 100x tighter and with two more shape functions (the
    CLI's ``verify --json``): each outcome's change (``checks``), ``converged_to`` and its
    ``worst`` outcome, the verdicts that changed, and the moment at rest against the statics."""
    return json.loads(_native.verify(_options(model, **options)))


def limit(
    key: str,
    lo: float,
    hi: float,
    criterion: str,
    *,
    grid: int = 21,
    log: bool = False,
    model: str = "paper",
    **options: Any,
) -> dict:
    """The value of ``key`` in [lo, hi] where ``criterion`` ("stable",
    "ramp_within_allowable", "tip_rising_at_exit", "ramp_stress_within_allowable") flips
    (the CLI's ``limit --json``)."""
    return json.loads(_native.limit(_options(model, **options), key, float(lo), float(hi),
                                    criterion, int(grid), bool(log)))


@dataclass
class MonteCarloResult:
    """A Monte Carlo run: ``summary`` (the CLI's ``summary.json``) and ``cases`` (its
    ``cases.csv``)."""

    summary: dict
    cases: pd.DataFrame


def _uncertainty(distributions: Mapping[str, str], correlations: Any) -> tuple:
    dists = [(str(k), str(v)) for k, v in dict(distributions).items()]
    if correlations is None:
        pairs = []
    elif isinstance(correlations, Mapping):
        pairs = [(str(a), str(b), float(r)) for (a, b), r in correlations.items()]
    else:
        pairs = [(str(a), str(b), float(r)) for a, b, r in correlations]
    return dists, pairs


def montecarlo(
    distributions: Mapping[str, str],
    n: int = 1000,
    *,
    seed: int = 1,
    correlations: Any = None,
    importance: Optional[str] = None,
    failed_runs: str = "exclude",
    out: Optional[str] = None,
    resume: bool = False,
    overwrite: bool = False,
    model: str = "paper",
    **options: Any,
) -> MonteCarloResult:
    """Sample uncertain keys: ``distributions`` maps keys to ``"normal(mean,sd)"``,
    ``"lognormal(median,sigma)"``, ``"uniform(lo,hi)"`` or ``"truncnormal(mean,sd,lo,hi)"``;
    ``correlations`` maps ``(key1, key2)`` to rho (Gaussian copula); ``importance`` names a
    criterion whose small failure probability is estimated by importance sampling;
    ``failed_runs`` says how cases that cannot run count ("exclude", the default, or "fail").
    Case i of seed S is the CLI's case i of seed S.

    With ``out``, the run is kept in that folder as the CLI's ``montecarlo --out`` keeps it
    (``cases.csv`` appended a block at a time, so a killed run loses at most one block);
    ``resume=True`` goes on with the run there, ``overwrite=True`` replaces its results."""
    if int(n) < 1:
        raise ValueError(f"n must be at least 1 (got {n})")
    opts = _options(model, **options)
    dists, pairs = _uncertainty(distributions, correlations)
    if out is not None:
        summary = _native.montecarlo_in_folder(opts, dists, pairs, int(seed), importance,
                                               str(failed_runs), int(n), str(out),
                                               bool(resume), bool(overwrite))
        with open(f"{out}/cases.csv", encoding="utf-8") as f:
            return MonteCarloResult(json.loads(summary), _table(f.read()))
    design = (_native.montecarlo_design(opts, dists, pairs, int(seed), importance)
              if importance else None)
    text = _native.montecarlo_cases(opts, dists, pairs, int(seed), design, 0, int(n))
    summary = _native.montecarlo_summary(opts, dists, pairs, int(seed), design, text, int(n),
                                         str(failed_runs))
    return MonteCarloResult(json.loads(summary), _table(text))


@dataclass
class Salvo:
    """A salvo: ``summary`` (the CLI's ``salvo --json``: ``rockets``, ``stable``, the extremes)
    and ``series`` (the whole salvo; ``rocket_on_ramp`` is 1, 2, ... during a launch, 0
    between rockets)."""

    summary: dict
    series: pd.DataFrame


def salvo(
    rockets: int = 4,
    interval: Optional[float] = None,
    *,
    schedule: Optional[Sequence[float]] = None,
    rocket_masses: Optional[Sequence[float]] = None,
    thrust_scales: Optional[Sequence[float]] = None,
    end: Optional[float] = None,
    model: str = "complete",
    output_step: Optional[float] = 1e-4,
    tubes: Optional[Sequence[Tuple[float, float]]] = None,
    **options: Any,
) -> Salvo:
    """Fire ``rockets`` rockets every ``interval`` seconds (or at the times of ``schedule``);
    each launch starts in the motion the previous one left the launcher in. Followed to ``end``
    (default: one interval after the last exit). ``tubes``: each rocket's tube as (lateral,
    vertical) offsets from the pack's axis [m], in firing order (``model="spatial"``). As the
    CLI's ``salvo``."""
    k = int(rockets)
    if k < 1:
        raise ValueError(f"rockets must be at least 1 (got {rockets})")
    if schedule is None:
        if interval is None and k > 1:
            raise ValueError("give the firing times: interval=T or schedule=[t1, t2, ...]")
        times = [i * float(interval or 0.0) for i in range(k)]
    else:
        times = [float(t) for t in schedule]
    solver = set(solver_options()) | {"thrust_table"}
    base = params(model, **{key: v for key, v in options.items() if key not in solver})
    masses = [float(m) for m in rocket_masses] if rocket_masses is not None else [base["rocket_mass"]] * k
    scales = [float(s) for s in thrust_scales] if thrust_scales is not None else [base["thrust_scale"]] * k
    for name, values in (("schedule", times), ("rocket_masses", masses), ("thrust_scales", scales)):
        if len(values) != k:
            raise ValueError(f"{name} gives {len(values)} values for {k} rockets")
    spacing = (times[-1] - times[0]) / (k - 1) if k > 1 else 1.0
    pack = [(float(y), float(z)) for y, z in tubes] if tubes is not None else None
    summary, columns, rows = _native.salvo(_options(model, **options), list(zip(masses, scales, times)),
                                           end, spacing, output_step, pack)
    return Salvo(json.loads(summary), pd.DataFrame(rows, columns=columns))

