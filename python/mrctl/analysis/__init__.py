"""Analysis of closed-loop runs: per-floor peak reductions (Figs. 5.3-5.4), the
Hinf and H2 indices of Tables 7.1-7.2, Welch power spectral densities (Figs.
7.5-7.6), tables of the seed's indices J1..J6 (Table 5.1) and, as an option, the
evaluation criteria J1-J17 of the structural-control benchmark problems (Ohtori et
al. 2004; `benchmark_criteria`), which are not the seed's J1-J6."""

from .benchmark_criteria import CRITERIA, benchmark_criteria, benchmark_criteria_over
from .h2 import h2_cost
from .hinf import LAMBDA_1, LAMBDA_2, controlled_output, hinf_index
from .indices_table import INDICES, IndicesTable, indices_table
from .psd import OUTPUTS, default_nperseg, output_psd, psd
from .reductions import QUANTITIES, Reductions, reduction_percent, reductions

__all__ = ["reductions", "reduction_percent", "Reductions", "QUANTITIES", "hinf_index",
           "controlled_output", "LAMBDA_1", "LAMBDA_2", "h2_cost", "psd", "output_psd",
           "default_nperseg", "OUTPUTS", "indices_table", "IndicesTable", "INDICES",
           "benchmark_criteria", "benchmark_criteria_over", "CRITERIA"]
