"""Campaigns: results streamed to JSON Lines and resumed, shards, the Ray backend trial for
trial equal to local processes, the HTML report and the CLI. Real (short) episodes."""

from __future__ import annotations

import json

import pytest

from sctc import study
from sctc.study.results import ResultsFile

# what a trial's record holds that does not depend on where or when it ran
VOLATILE = {"wall_time_s", "out_dir"}


def _same(a: dict, b: dict) -> dict:
    return {
        k: (a.get(k), b.get(k))
        for k in set(a) | set(b) - VOLATILE
        if k not in VOLATILE and a.get(k) != b.get(k)
    }


def test_shards_split_the_plan_without_overlap():
    todo = study.plan(["open_drawer", "open_door"], 3, ["semg", "spacemouse"])
    parts = [study.shard(todo, k, 4) for k in range(1, 5)]
    assert sorted(t.key for p in parts for t in p) == sorted(t.key for t in todo)
    assert all(abs(len(p) - len(todo) / 4) <= 1 for p in parts)
    for bad in ("0/4", "5/4", "2", "a/b"):
        with pytest.raises(ValueError, match="K/N"):
            study.parse_shard(bad)


def test_results_stream_and_resume(tmp_path):
    path = tmp_path / "trials.jsonl"
    kw = dict(
        tasks=["open_drawer"],
        trials=2,
        profiles=["semg"],
        controls=["shared"],
        workers=1,
        max_time_s=1.5,
        results=path,
    )
    seen = []
    first = study.run_study(progress=lambda d, n, r: seen.append(d), **kw)
    lines = path.read_text().splitlines()
    assert len(lines) == 2 and seen == [1, 2]
    assert {json.loads(x)["seed"] for x in lines} == {0, 1}
    # a torn last line (the study was killed mid-write) is ignored, and its trial rerun
    path.write_text(lines[0] + "\n" + lines[1][:20])
    again = study.run_study(**kw)
    assert again["config"]["resumed"] == 1
    assert len(ResultsFile(path).done()) == 2
    for a, b in zip(first["trials"], again["trials"]):
        assert not _same(a, b)
    # nothing left: a rerun runs no trial
    assert study.run_study(**kw)["config"]["resumed"] == 2


def test_ray_and_local_agree_trial_for_trial():
    import ray  # noqa: F401 - the ray extra, which the README's test command installs

    kw = dict(
        tasks=["open_drawer"],
        trials=2,
        profiles=["semg"],
        controls=["shared", "manual"],
        workers=2,
        max_time_s=2.0,
    )
    local = study.run_study(backend="local", **kw)
    ray_ = study.run_study(backend="ray", **kw)
    assert len(local["trials"]) == len(ray_["trials"]) == 4
    for a, b in zip(local["trials"], ray_["trials"]):
        assert not _same(a, b), (a["control"], a["seed"], _same(a, b))
    assert local["tasks"] == ray_["tasks"]


def test_report_and_cli(tmp_path, capsys):
    from sctc.cli import main

    out = tmp_path / "report"
    rc = main(
        [
            "study",
            "--tasks",
            "open_drawer",
            "--trials",
            "1",
            "--profiles",
            "semg",
            "--workers",
            "1",
            "--max-time",
            "1.5",
            "--report",
            str(out),
            "--json",
        ]
    )
    assert rc == 0
    res = json.loads(capsys.readouterr().out)
    cell = res["tasks"]["open_drawer"]["shared"]
    assert cell["success_ci95"][0] <= cell["success_rate"] <= cell["success_ci95"][1]
    assert "time_ratio_all" in res["comparisons"]["open_drawer"]["semg"]
    page = (out / "index.html").read_text()
    assert "The paper's Table I" in page and page.count("<svg") >= 3
    assert "37 s users / 30 s expert" in page
    assert json.loads((out / "study.json").read_text())["trials"]
    assert main(["study", "--shard", "3/2"]) == 2
