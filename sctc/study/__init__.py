"""The pilot study in simulation (the paper's Sec. V, Table I): every task with shared and
with manual control, across user profiles and seeds, on local processes or Ray.

Each trial is ``run_episode(task, make_user(profile, seed), control, seed)``; it depends on
nothing but its (task, control, profile, seed, options), so any trial reruns alone with the
same result, on any backend. Times are simulated seconds. The pipeline: :mod:`.trials`
(plan, shard, one trial) -> :mod:`.backends` (where they run) -> :mod:`.results` (the JSON
Lines stream, resume) -> :mod:`.summary` (every trial counted) -> :mod:`.table` and
:mod:`.report` (the paper's Table I beside the study's).
"""

from sctc.study.progress import ProgressBar, print_progress
from sctc.study.run import run_study
from sctc.study.summary import aggregate, compare, summarize
from sctc.study.table import PAPER, format_table
from sctc.study.trials import CONTROLS, DEFAULT_TASKS, Trial, parse_shard, plan, run_trial, shard

__all__ = [
    "CONTROLS",
    "DEFAULT_TASKS",
    "PAPER",
    "ProgressBar",
    "Trial",
    "aggregate",
    "compare",
    "format_table",
    "parse_shard",
    "plan",
    "print_progress",
    "run_study",
    "run_trial",
    "shard",
    "summarize",
]
