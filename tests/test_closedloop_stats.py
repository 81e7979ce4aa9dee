"""Bootstrap intervals and paired comparisons of closed-loop runs: seeded and byte-stable, the
interval covers a known mean about 95 % of the time, the sign test and a hand-made pair of runs
give the hand-computed values."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from nmp_sumo.closedloop.stats import bootstrap_ci, paired, sign_test
from nmp_sumo.closedloop.suites import aggregate, tables

EXE = str(Path(sys.executable).parent / "nmp-sumo")


def test_bootstrap_is_seeded_and_gives_the_same_bytes():
    v = np.random.default_rng(0).normal(50, 10, 20)
    a, b = bootstrap_ci(v, seed=7), bootstrap_ci(v, seed=7)
    assert repr(a) == repr(b)
    assert a != bootstrap_ci(v, seed=8)
    assert a[0] < v.mean() < a[1]
    assert bootstrap_ci([], seed=0) is None
    assert bootstrap_ci([3.0, 3.0], seed=0) == (3.0, 3.0)


def test_bootstrap_covers_the_true_mean_about_95_percent():
    rng = np.random.default_rng(1)
    hits = 0
    for k in range(200):
        v = rng.exponential(2.0, 40)  # skewed; true mean 2
        lo, hi = bootstrap_ci(v, seed=k, n_boot=2000)
        hits += lo <= 2.0 <= hi
    assert 0.88 <= hits / 200 <= 0.99  # percentile bootstrap slightly under-covers at n = 40


def test_sign_test_by_hand():
    assert sign_test([1, 2, 3, 4, 5]) == pytest.approx(2 / 32)
    assert sign_test([1, -1]) == 1.0
    assert sign_test([0, 0]) == 1.0
    assert sign_test([1] * 9 + [-1]) == pytest.approx(2 * 11 / 1024)


def _episode(planner, suite, seed, ds, rc, coll=0):
    return {"planner": planner, "suite": suite, "seed": seed, "status": "ok",
            "metrics": {"driving_score": ds, "route_completion": rc, "cls": 0.5, "collisions": coll,
                        "collisions_at_fault": 0}}


def test_compare_gives_the_hand_computed_difference(tmp_path):
    a = {0: 90.0, 1: 80.0, 2: 70.0, 3: 60.0, 4: 50.0}
    b = {0: 85.0, 1: 80.0, 2: 75.0, 3: 50.0, 5: 10.0}  # seed 4 only in a, 5 only in b
    for planner, vals in (("a", a), ("b", b)):
        d = tmp_path / "episodes" / planner
        d.mkdir(parents=True)
        (d / "traffic_light.jsonl").write_text(
            "".join(json.dumps(_episode(planner, "traffic_light", s, v, v / 100)) + "\n" for s, v in vals.items()))
    proc = subprocess.run([EXE, "compare", str(tmp_path), "a", "b"], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    r = json.loads(proc.stdout.strip().splitlines()[-1])["suites"]["traffic_light"]
    # shared seeds 0-3: differences +5, 0, -5, +10
    assert r["seeds"] == 4 and r["diff"] == pytest.approx(2.5)
    assert (r["wins"], r["losses"], r["ties"]) == (2, 1, 1)
    assert r["p_sign"] == pytest.approx(1.0)
    assert r["ci95"][0] < 2.5 < r["ci95"][1]
    assert r["mean_a"] == pytest.approx(75.0) and r["mean_b"] == pytest.approx(72.5)
    direct = paired({s: a[s] for s in range(4)}, {s: b[s] for s in range(4)}, seed=0)
    assert direct.diff == pytest.approx(2.5) and direct.seeds == 4
    bad = subprocess.run([EXE, "compare", str(tmp_path), "a", "zzz"], capture_output=True, text=True, timeout=120)
    assert bad.returncode == 2 and bad.stderr.strip().count("\n") == 0 and "zzz" in bad.stderr
    # the same planner name, B's episodes from another folder: the same pairing
    other = tmp_path.parent / f"{tmp_path.name}_other"
    (other / "episodes" / "a").mkdir(parents=True)
    (other / "episodes" / "a" / "traffic_light.jsonl").write_text(
        (tmp_path / "episodes" / "b" / "traffic_light.jsonl").read_text())
    proc = subprocess.run([EXE, "compare", str(tmp_path), "a", "a", "--against", str(other)],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    r2 = json.loads(proc.stdout.strip().splitlines()[-1])["suites"]["traffic_light"]
    assert r2["seeds"] == 4 and r2["diff"] == pytest.approx(2.5) and (r2["wins"], r2["losses"]) == (2, 1)
    bad = subprocess.run([EXE, "compare", str(tmp_path), "a", "a", "--against", str(tmp_path / "nope")],
                         capture_output=True, text=True, timeout=120)
    assert bad.returncode == 2 and "nope" in bad.stderr and "no episodes/" in bad.stderr


def test_summary_rows_carry_intervals_and_the_table_shows_them():
    rs = [_episode("p", "town", s, ds, ds / 100, coll) for s, (ds, coll) in enumerate([(80, 0), (60, 1), (100, 0), (40, 2)])]
    row = aggregate(rs)["p"]["town"]
    assert row["driving_score"] == 70.0
    lo, hi = row["driving_score_ci95"]
    assert 40 <= lo < 70 < hi <= 100
    assert row["collisions"] == 3 and 0 <= row["collisions_ci95"][0] < 0.75 < row["collisions_ci95"][1] <= 2
    md, csv_text = tables({"p": {"town": row}})
    assert f"70.0 [{lo:.1f}, {hi:.1f}]" in md
    assert "driving_score_ci95_lo" in csv_text.splitlines()[0]
    assert aggregate(rs) == aggregate(list(rs))  # seeded: the same intervals again


def test_summary_rows_give_the_smallest_pet_and_largest_drac_over_episodes_with_an_encounter():
    rs = [_episode("p", "x", s, 100, 1.0) for s in range(3)]
    for r, pet, drac in zip(rs, (2.5, None, 0.9), (1.2, float("nan"), 4.1)):
        r["metrics"]["min_pet"], r["metrics"]["max_drac"] = pet, drac
    row = aggregate(rs)["p"]["x"]
    assert row["min_pet"] == 0.9 and row["max_drac"] == 4.1
    for r in rs:  # no yielding encounter anywhere: no value
        r["metrics"]["min_pet"] = r["metrics"]["max_drac"] = None
    assert aggregate(rs)["p"]["x"]["min_pet"] is None
