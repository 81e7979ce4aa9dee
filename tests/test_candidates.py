"""The checkpoints in training/checkpoints/ (the shipped planner's earlier stages and the planner
it replaced): each loads (weights only), runs, and carries its provenance beside it, with the
operating point and step count the file holds; none is the shipped file."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import torch

from nmp_sumo.model.checkpoint import load_checkpoint, read_checkpoint

ROOT = Path(__file__).resolve().parent.parent
CANDIDATES = sorted((ROOT / "training" / "checkpoints").glob("*.pt"))


def test_there_are_candidates():
    assert CANDIDATES, "training/checkpoints/ holds no candidate"


@pytest.mark.parametrize("path", CANDIDATES, ids=lambda p: p.stem)
def test_candidate_loads_runs_and_matches_its_provenance(path):
    from nmp_sumo.model.shipped import shipped_checkpoint

    model, preset, cfg, step = load_checkpoint(path)
    prov = json.loads(path.with_suffix(".json").read_text())
    # a staged record (the planner shipped before) counts the last stage's steps, as the shipped one
    assert (prov["stages"][-1]["steps"] if "stages" in prov else prov["steps"]) == step
    assert prov["det_threshold"]["value"] == pytest.approx(cfg.det_threshold)
    assert prov["status"]  # what it is
    assert path.read_bytes() != shipped_checkpoint().read_bytes()  # the shipped model lives in the package
    if "recipe" in prov:
        assert Path(ROOT / prov["recipe"].split()[0]).exists(), prov["recipe"]
    g = preset.grid
    c = next(model.parameters()).shape[1]
    with torch.no_grad():
        out = model.eval()(torch.zeros(1, c, g.H, g.W))
    assert torch.isfinite(out.cost).all()


BASELINES = sorted((ROOT / "training" / "checkpoints" / "baselines").glob("*.pt"))


def test_the_learned_baselines_are_there():
    assert {p.stem for p in BASELINES} == {"il", "ego_motion"}


@pytest.mark.parametrize("path", BASELINES, ids=lambda p: p.stem)
def test_baseline_loads_plans_and_matches_its_provenance(path):
    """The paper's learned baselines (Table 1) that `drive --planner il|ego-motion` and `eval`
    take: each is the model its name says, plans a finite trajectory from a standing start, and
    its JSON gives the steps it holds and the data it saw."""
    model, preset, cfg, step = load_checkpoint(path)
    prov = json.loads(path.with_suffix(".json").read_text())
    assert cfg.model == {"il": "il", "ego_motion": "ego-motion"}[path.stem] == prov["model"]
    assert prov["steps"] == step and prov["status"] and prov["command"].startswith("nmp-sumo train")
    assert Path(ROOT / prov["recipe"].split()[0]).exists(), prov["recipe"]
    g, t = preset.grid, preset.time
    past = torch.zeros(1, t.num_sweeps, 2)
    with torch.no_grad():
        if cfg.model == "il":
            xy = model(torch.zeros(1, read_checkpoint(path)["in_channels"], g.H, g.W), past)
        else:
            xy = model(past)
    assert xy.shape == (1, t.num_plan_steps, 2) and torch.isfinite(xy).all()
    assert torch.equal(xy[0, 0], torch.zeros(2))  # plans start at the ego
