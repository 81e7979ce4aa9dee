"""``nmp-sumo eval`` end to end on synthetic data with tiny checkpoints: tables, CSV, figures,
marked empty rows, and the clear errors."""

import dataclasses
import json

import pytest
import torch

from nmp_sumo.config import get_preset
from nmp_sumo.errors import UserError
from nmp_sumo.evaluation.openloop import ablation_id, load_methods, main, pick_figures
from nmp_sumo.dataset.sample import SyntheticDataset
from nmp_sumo.model.config import TrainConfig, apply_overrides
from nmp_sumo.training.train import train

torch.set_num_threads(1)
TINY = get_preset("tiny")


@pytest.fixture(scope="module")
def ckpts(tmp_path_factory):
    root = tmp_path_factory.mktemp("runs")
    base = TrainConfig(preset="tiny", batch_size=2, steps=2, warmup_steps=1, val_every=0,
                       ckpt_every=0, progress=False, tensorboard=False)
    out = {}
    for name, cfg in (("nmp", apply_overrides(base, ["loss.num_negatives=16"])),
                      ("ego", dataclasses.replace(base, model="ego-motion")),
                      ("il", dataclasses.replace(base, model="il"))):
        train(cfg, SyntheticDataset(TINY, 4), None, root / name)
        out[name] = str(root / name / "last.pt")
    return out


def test_eval_writes_every_table_and_figures(ckpts, tmp_path):
    rep = tmp_path / "rep"
    assert main(["--checkpoint", ckpts["nmp"], "--checkpoint", ckpts["ego"], "--checkpoint",
                 ckpts["il"], "--label", "NMP full", "--data", "synthetic:5", "--split", "test",
                 "--out", str(rep), "--manual", "--plan-samples", "200", "--figures", "3"]) == 0
    md = (rep / "tables.md").read_text()
    for title in ("Table 1", "Table 2", "Table 3", "Table 4"):
        assert title in md
    for row in ("NMP full", "Ego-motion", "IL", "Manual Cost", "FaF (paper only)",
                "Model 5 (full): NMP full"):
        assert row in md, row
    assert "nan" not in md.lower()
    diag = md.split("### Learned cost at other vehicles (diagnostic)")[1]
    assert "| NMP full |" in diag.split("###")[0]
    assert "| 0.281 |" in md  # the paper's Ego-motion L2 at 1 s, in the paper column group
    res = json.loads((rep / "results.json").read_text())
    assert res["num_samples"] == 5
    col = res["methods"]["NMP full"]["planning"]["collision"]
    assert all(0.0 <= v <= 100.0 for v in col.values())
    assert len(list((rep / "figures").glob("*.png"))) == 3
    assert (rep / "table3_planning.csv").read_text().startswith("method,L2 1.0s (m)")
    # the orientation table: our own (no paper columns), one row per perceiving NMP
    orient = md.split("### Detection orientation")[1].split("###")[0]
    assert "| NMP full |" in orient and "paper:" not in orient
    head = (rep / "orientation.csv").read_text().splitlines()[0]
    assert head.startswith("method,matched % 0-5 deg,median error 0-5 deg") and "paper" not in head
    bins = res["methods"]["NMP full"]["orientation"]
    assert [b["lo"] for b in bins] == [0.0, 5.0, 15.0, 35.0, 60.0]
    # the vehicles ahead: three bands in the ego's corridor and the rest, every vehicle once
    ahead = md.split("### Detection of the vehicles ahead")[1].split("###")[0]
    assert "| NMP full |" in ahead and "paper:" not in ahead
    assert (rep / "vehicles_ahead.csv").read_text().startswith("method,n 0-10 m,matched % 0-10 m")
    bands = res["methods"]["NMP full"]["vehicles_ahead"]
    assert [b["lo"] for b in bands] == [0.0, 10.0, 20.0, None]
    assert sum(b["vehicles"] for b in bands) == sum(b["vehicles"] for b in bins)


def test_empty_split_gives_marked_empty_rows(ckpts, tmp_path):
    rep = tmp_path / "rep"
    assert main(["--checkpoint", ckpts["nmp"], "--data", "synthetic:0", "--out", str(rep),
                 "--figures", "2"]) == 0
    md = (rep / "tables.md").read_text()
    assert "EMPTY SPLIT" in md and "nan" not in md.lower()
    row = next(line for line in md.splitlines() if line.startswith("| NMP"))
    cells = row.split("|")[2:14]
    assert all(c.strip() == "—" for c in cells), row
    assert "nan" not in (rep / "table4_detection.csv").read_text().lower()


def test_checkpoint_of_another_preset_is_a_clear_error(ckpts):
    with pytest.raises(UserError, match="grid"):
        load_methods([ckpts["nmp"]], [], SyntheticDataset(get_preset("cpu"), 1), False, False)
    with pytest.raises(UserError, match="--acc"):
        load_methods([ckpts["nmp"]], [], SyntheticDataset(TINY, 1), True, False)
    with pytest.raises(UserError, match="--manual"):
        load_methods([ckpts["ego"]], [], SyntheticDataset(TINY, 1), False, True)
    with pytest.raises(UserError, match="checkpoint"):
        main(["--checkpoint", "/nonexistent.pt", "--data", "synthetic:1", "--out", "/tmp/x"])


def test_ablation_rows_and_figure_picks():
    base = TrainConfig(preset="cpu")
    assert ablation_id(base) == "Model 5 (full)"
    assert ablation_id(dataclasses.replace(base, detection_only=True)).startswith("Model 1")
    assert ablation_id(dataclasses.replace(base, input_sweeps=5)).startswith("Model 3")
    assert ablation_id(apply_overrides(base, ["loss.use_gamma=false"])).startswith("Model 4")
    picks = pick_figures({"red_light": [5], "queue": [7, 9], "left_turn": []}, 100, 6)
    assert (5, "red_light") in picks and (7, "queue") in picks and len(picks) == 6
