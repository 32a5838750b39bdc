"""Type stubs of the compiled extension (`python/src/lib.rs`). Every function takes the
options dict that `launcher._options` builds and raises ValueError with the CLI's message."""

from typing import Optional, Sequence, Tuple

import numpy as np
import numpy.typing as npt

__version__: str

Options = dict
Pairs = Sequence[Tuple[str, str]]
Correlations = Sequence[Tuple[str, str, float]]

def simulate_case(options: Options, output_step: Optional[float]) -> Tuple[str, list[str], npt.NDArray[np.float64]]: ...
def sweep_cases(options: Options, columns: Sequence[str], values: Sequence[Sequence[float]], first_index: int) -> str: ...
def parameters(options: Options) -> str: ...
def modes(options: Options, at_travel: Optional[float], travel_scan: Optional[int]) -> str: ...
def identify(
    t: Sequence[float],
    channels: Sequence[Tuple[str, Sequence[float]]],
    selected: Sequence[str],
    start: Optional[float],
    end: Optional[float],
    order: Optional[int],
) -> str: ...
def fit(
    options: Options,
    t: Sequence[float],
    channels: Sequence[Tuple[str, Sequence[float]]],
    keys: Sequence[str],
    weights: Sequence[Tuple[str, float]],
    start: Optional[float],
    end: Optional[float],
    max_iterations: int,
) -> str: ...
def sensitivity(options: Options) -> str: ...
def verify(options: Options) -> str: ...
def limit(options: Options, key: str, lo: float, hi: float, criterion_name: str, grid: int, log: bool) -> str: ...
def montecarlo_design(options: Options, distributions: Pairs, correlations: Correlations, seed: int, criterion_name: str) -> str: ...
def montecarlo_cases(options: Options, distributions: Pairs, correlations: Correlations, seed: int, design_json: Optional[str], start: int, end: int) -> str: ...
def montecarlo_summary(options: Options, distributions: Pairs, correlations: Correlations, seed: int, design_json: Optional[str], cases_csv: str, n: int, failed_runs: str = "exclude") -> str: ...
def montecarlo_in_folder(
    options: Options,
    distributions: Pairs,
    correlations: Correlations,
    seed: int,
    importance: Optional[str],
    failed_runs: str,
    n: int,
    out: str,
    resume: bool,
    overwrite: bool,
) -> str: ...
def models() -> str: ...
def flags() -> list[str]: ...
def solver_options() -> list[str]: ...
def salvo(options: Options, rockets: Sequence[Tuple[float, float, float]], end_at: Optional[float], after_last: float, output_step: Optional[float], tubes: Optional[Sequence[Tuple[float, float]]] = None) -> Tuple[str, list[str], npt.NDArray[np.float64]]: ...
