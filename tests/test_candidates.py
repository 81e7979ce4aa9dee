"""The checkpoints in training/checkpoints/ (the shipped planner's earlier stages and the planner
it replaced): each loads (weights only), runs, and carries its provenance beside it, with the
operating point and step count the file holds; none is the shipped file."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import torch

from nmp_sumo.model.checkpoint import load_checkpoint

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
