"""``--set section.key=value`` reaches every field of every section of ``train``, ``eval`` and
``drive``; a bad section, key or value is one line with exit 2 from the real CLI; ``train`` and
``eval`` record what they ran with in ``config.json``; the sim's step is the preset's."""

from __future__ import annotations

import dataclasses
import json
import math
import subprocess
import sys
from pathlib import Path

import pytest
import torch

from cli_checks import assert_one_line_error
from nmp_sumo.closedloop.drive import check_config
from nmp_sumo.closedloop.drive import main as drive_main
from nmp_sumo.closedloop.drive_settings import (READS, drive_sections, job_items,
                                                job_sections, resolve)
from nmp_sumo.closedloop.loop import LoopConfig
from nmp_sumo.closedloop.suites import Job, run_job
from nmp_sumo.config import DEFAULT_PRESET, PRESETS, TimeConfig, get_preset
from nmp_sumo.errors import UserError
from nmp_sumo.evaluation.openloop import EvalConfig, eval_sections
from nmp_sumo.evaluation.openloop import main as eval_main
from nmp_sumo.model.config import TrainConfig, apply_overrides as train_overrides
from nmp_sumo.model.decode import DetectionConfig
from nmp_sumo.model.sampler import SamplerConfig
from nmp_sumo.planning.acc import IDMConfig
from nmp_sumo.planning.base import PlannerInput
from nmp_sumo.planning.guard import GuardConfig
from nmp_sumo.planning.pdm import PDMConfig
from nmp_sumo.settings import (CONFIG_FILE, apply_overrides, canonical_items, convert, differing_keys,
                               known_keys, read_config, resolved_config, to_text, write_config)
from nmp_sumo.sim.session import SimConfig, SumoInputs, sumo_args
from nmp_sumo.sim.tracker import TrackerConfig
from nmp_sumo.training.cli import main as train_main

torch.set_num_threads(1)
EXE = str(Path(sys.executable).parent / "nmp-sumo")
TINY_TRAIN = ["--data", "synthetic:4", "--preset", "tiny", "--steps", "1", "--set", "tensorboard=false",
              "--set", "progress=false", "--set", "val_every=0", "--set", "batch_size=2",
              "--set", "loss.num_negatives=16"]

DRIVE_SECTIONS = {"sampler": SamplerConfig(), "guard": GuardConfig(), "pdm": PDMConfig(),
                  "idm": IDMConfig(), "tracker": TrackerConfig(), "sim": SimConfig(), "loop": LoopConfig()}
assert drive_sections() == DRIVE_SECTIONS  # drive's own sections, the dataclasses named here
COMMANDS = {"train": {"train": TrainConfig()}, "eval": eval_sections(), "drive": DRIVE_SECTIONS}


def _get(sections: dict, key: str):
    parts = key.split(".")
    v = sections[parts[0]]
    for p in parts[1:]:
        v = getattr(v, p)
    return v


def _candidates(v):
    """Values of ``v``'s type to try, other than ``v`` first, ``v`` itself last."""
    if isinstance(v, bool):
        return [not v, v]
    if isinstance(v, int):
        return [v + 1, max(0, v - 1), v * 2, v]
    if isinstance(v, float):
        return [v * 1.1, v * 0.9, v + 0.1, v - 0.1, v + 1.0, v]
    if isinstance(v, tuple):
        if v and isinstance(v[0], float):
            return [tuple(x * 0.9 for x in v), (*v, v[-1]), v]
        return [(*v, "--x"), v]
    # the choices of the string fields (each config checks its own; an invalid one is skipped)
    return [c for c in ("paper", "il", "x.pt", "focal", "fp32", "perception_heads") if c != v] + [v]


def _first_valid(sections: dict, key: str):
    """The first candidate the dataclass accepts (its own ``__post_init__`` decides)."""
    parts = key.split(".")
    v = _get(sections, key)
    for c in [c for c in _candidates(v) if c != v] + [v]:
        try:
            obj = sections[parts[0]]
            chain = [obj]
            for p in parts[1:-1]:
                chain.append(getattr(chain[-1], p))
            new = dataclasses.replace(chain[-1], **{parts[-1]: c})
            for parent, p in zip(reversed(chain[:-1]), reversed(parts[1:-1])):
                new = dataclasses.replace(parent, **{p: new})
            return c
        except ValueError:
            continue
    raise AssertionError(f"{key}: not even its default is valid")


@pytest.mark.parametrize("command", sorted(COMMANDS))
def test_every_key_of_every_section_is_reachable_by_set(command):
    sections = COMMANDS[command]
    keys = known_keys(sections)
    fields = sum(len(dataclasses.fields(s)) for s in sections.values())
    assert len(keys) >= fields  # nested sections add their keys
    changed = 0
    for key in keys:
        want = _first_valid(sections, key)
        out = apply_overrides(sections, [f"{key}={to_text(want)}"])
        got = _get(out, key)
        assert got == want and type(got) is type(want), key
        # and it is the value the run records
        rec = resolved_config(out)
        for p in key.split("."):
            rec = rec[p]
        assert rec == (list(want) if isinstance(want, tuple) else want), key
        changed += want != _get(sections, key)
    # a key that applied its default again proves nothing: nearly all must change the value
    assert changed >= len(keys) - 1, (command, changed, len(keys))  # train.trainable needs two more


def test_text_round_trips_every_type():
    for v, typ in ((0.1, float), (1e-39, float), (-5.0, float), (7, int), (True, bool), (False, bool),
                   ("ohem", str), ((1.0, -1.0), tuple[float, ...]), ((), tuple[str, ...]),
                   (("--a", "b"), tuple[str, ...]), ((2, 3), tuple[int, int])):
        assert convert(to_text(v), typ) == v
    assert convert("(1, 2,3)", tuple[float, ...]) == (1.0, 2.0, 3.0)
    assert convert("0.5,", tuple[float, ...]) == (0.5,)
    for text, typ in (("maybe", bool), ("1.5", int), ("x", float), ("1,2", tuple[int, int, int])):
        with pytest.raises(ValueError):
            convert(text, typ)


def test_settings_of_one_config_apply_together_and_train_keeps_its_old_keys():
    # each alone is invalid; together (in any order) they are a perception-heads fine-tune
    cfg = train_overrides(TrainConfig(), ["trainable=perception_heads", "init_from=x.pt",
                                          "detection_only=true"])
    assert (cfg.trainable, cfg.init_from, cfg.detection_only) == ("perception_heads", "x.pt", True)
    a = train_overrides(TrainConfig(), ["lr=3e-4", "loss.gamma=5", "loss.use_gamma=false"])
    b = train_overrides(TrainConfig(), ["train.lr=3e-4", "train.loss.gamma=5", "train.loss.use_gamma=no"])
    assert a == b and a.lr == 3e-4 and a.loss.gamma == 5.0 and a.loss.use_gamma is False
    assert train_overrides(TrainConfig(), ["lr=1e-3", "lr=2e-3"]).lr == 2e-3  # the later wins


def test_bad_items_are_one_line_errors_naming_the_item():
    with pytest.raises(UserError, match=r"unknown section 'samplr' \(known sections: sampler, guard"):
        apply_overrides(DRIVE_SECTIONS, ["samplr.max_accel=3"])
    with pytest.raises(UserError, match=r"unknown key 'guard.margin' \(known: guard.score_threshold"):
        apply_overrides(DRIVE_SECTIONS, ["guard.margin=1"])
    with pytest.raises(UserError, match=r"--set loop.history_len=1.5: '1.5' is not a valid int"):
        apply_overrides(DRIVE_SECTIONS, ["loop.history_len=1.5"])
    # the dataclass's own check, naming the item that broke it
    with pytest.raises(UserError, match=r"^--set sampler.check_dt=-1: check_dt: must be > 0"):
        apply_overrides(DRIVE_SECTIONS, ["sampler.max_accel=3", "sampler.check_dt=-1"])
    with pytest.raises(UserError, match="'sim' is a section"):
        apply_overrides(DRIVE_SECTIONS, ["sim=1"])
    with pytest.raises(UserError, match="expected section.key=value"):
        apply_overrides(DRIVE_SECTIONS, ["sim.step_length"])
    unchanged = dict(DRIVE_SECTIONS)
    apply_overrides(DRIVE_SECTIONS, ["sim.step_length=0.2"])
    assert DRIVE_SECTIONS == unchanged and DRIVE_SECTIONS["sim"].step_length == 0.1


def _cli(*args):
    return subprocess.run([EXE, *args], capture_output=True, text=True, timeout=300)


def test_bad_section_key_and_value_are_one_line_errors_from_the_real_cli(tmp_path):
    ev = ["eval", "--data", "synthetic:1", "--out", str(tmp_path / "rep")]
    assert_one_line_error(_cli(*ev, "--set", "samplr.max_accel=3"), "samplr", "eval, sampler, detection")
    assert_one_line_error(_cli(*ev, "--set", "detection.nms_iou=2"), "detection.nms_iou=2",
                          "nms_iou: must be in (0, 1]")
    tr = ["train", *TINY_TRAIN, "--out", str(tmp_path / "run")]
    assert_one_line_error(_cli(*tr, "--set", "train.loss.gama=1"), "'train.loss.gama'", "train.loss.gamma")
    assert not (tmp_path / "rep").exists() and not (tmp_path / "run").exists()


def test_train_and_eval_write_their_resolved_config(tmp_path):
    run = tmp_path / "run"
    assert train_main([*TINY_TRAIN, "--out", str(run), "--set", "train.lr=0.002",
                       "--set", "loss.gamma=5", "--set", "train.loss.reg_weights=1,1,1,1,2,2"]) == 0
    rec = read_config(run)
    # written before the first step, so before the step's checkpoint
    assert (run / CONFIG_FILE).stat().st_mtime_ns <= (run / "last.pt").stat().st_mtime_ns
    with pytest.raises(UserError, match="already holds a run"):  # and never over a run it refuses
        train_main([*TINY_TRAIN, "--out", str(run), "--set", "train.lr=0.005"])
    assert read_config(run) == rec
    assert rec["train"]["lr"] == 0.002 and rec["train"]["steps"] == 1 and rec["train"]["batch_size"] == 2
    assert rec["train"]["loss"]["gamma"] == 5.0 and rec["train"]["loss"]["reg_weights"] == [1, 1, 1, 1, 2, 2]
    assert rec["preset"]["name"] == "tiny" and rec["preset"]["time"]["sim_dt"] == 0.1
    assert TrainConfig.from_dict(rec["train"]) == train_overrides(
        TrainConfig(preset="tiny"), TINY_TRAIN[7::2] + ["steps=1", "lr=0.002", "loss.gamma=5",
                                                       "loss.reg_weights=1,1,1,1,2,2"])

    rep = tmp_path / "rep"
    assert eval_main(["--checkpoint", str(run / "last.pt"), "--data", "synthetic:2", "--out", str(rep),
                      "--figures", "0", "--set", "eval.plan_samples=50", "--set", "sampler.max_accel=3",
                      "--set", "detection.nms_iou=0.2", "--set", "detection.max_detections=7"]) == 0
    rec = read_config(rep)
    assert set(rec) == {"eval", "sampler", "detection"}
    assert rec["eval"] == dataclasses.asdict(EvalConfig(plan_samples=50, figures=0))
    assert rec["sampler"] == dataclasses.asdict(SamplerConfig(max_accel=3.0))
    assert rec["detection"] == dataclasses.asdict(DetectionConfig(nms_iou=0.2, max_detections=7))
    assert "sampler 50 candidates" in (rep / "tables.md").read_text()  # the run used what it records


def test_write_config_is_atomic_json(tmp_path):
    path = write_config(tmp_path / "out", {"loop": LoopConfig(), "x": TrainConfig(lr=math.pi)})
    assert path.name == CONFIG_FILE and [p.name for p in path.parent.iterdir()] == [CONFIG_FILE]
    rec = json.loads(path.read_text())
    assert rec["loop"]["horizon"] == 3.0 and rec["x"]["lr"] == math.pi
    write_config(tmp_path / "out", {"loop": LoopConfig(horizon=2.0)})  # replaced whole
    assert read_config(path) == {"loop": dataclasses.asdict(LoopConfig(horizon=2.0))}


def test_the_sim_step_is_the_presets_sim_dt():
    for name, preset in PRESETS.items():
        sim = SimConfig.for_time(preset.time, lanechange_duration=2.0)
        assert sim.step_length == preset.time.sim_dt and sim.lanechange_duration == 2.0, name
        args = sumo_args(SumoInputs(net=Path("n.net.xml")), 0, sim)
        assert args[args.index("--step-length") + 1] == f"{preset.time.sim_dt:g}", name
        sim.check_time(preset.time)
    assert SimConfig().step_length == get_preset(DEFAULT_PRESET).time.sim_dt == 0.1
    with pytest.raises(ValueError, match=r"step_length: 0.05 s differs .* time.sim_dt = 0.1 s"):
        SimConfig(step_length=0.05).check_time(TimeConfig())


def test_the_presets_clock_owns_the_planners_horizon():
    """The defaults that used to be literals are the default preset's TimeConfig (the shipped
    presets' values: 3.0 s in 7 steps of 0.5 s, 10 sweeps every 0.1 s)."""
    tc = get_preset(DEFAULT_PRESET).time
    assert (tc.horizon, tc.plan_dt, tc.sim_dt, tc.history) == (3.0, 0.5, 0.1, pytest.approx(0.9))
    assert (PlannerInput.horizon, PlannerInput.dt) == (tc.horizon, tc.plan_dt)
    # the loop's defaults are the preset's clock, and for_time follows another clock
    lc = LoopConfig()
    assert (lc.horizon, lc.plan_dt, lc.history_dt, lc.history_len) == (tc.horizon, tc.plan_dt,
                                                                       tc.sweep_dt, tc.num_sweeps)
    tiny = get_preset("tiny").time
    lt = LoopConfig.for_time(tiny, replan_hz=5.0)
    assert (lt.horizon, lt.plan_dt, lt.history_dt, lt.history_len, lt.replan_hz) == (
        tiny.horizon, tiny.plan_dt, tiny.sweep_dt, tiny.num_sweeps, 5.0)
    assert 1.0 / lc.replan_hz / tc.sim_dt == pytest.approx(tc.sim_steps(1.0 / lc.replan_hz))
    assert tc.sim_steps(tc.plan_dt) == 5 and tc.sim_steps(tc.sweep_dt) == 1
    with pytest.raises(ValueError, match="period"):
        tc.sim_steps(0.25)
    with pytest.raises(ValueError, match="plan_dt: 0.55 s is not a whole number"):
        TimeConfig(plan_dt=0.55)
    slow = TimeConfig(plan_dt=1.0, num_plan_steps=4)
    inp = PlannerInput.for_time(slow, time=0.0, ego=None, world=None, route_edges=(), history=None)
    assert (inp.horizon, inp.dt) == (3.0, 1.0)


# --- drive ---------------------------------------------------------------------------------------

def test_every_drive_key_a_planner_reads_travels_with_its_job():
    """Each key of a section some planner reads, set on the command line, is the value the job's
    worker rebuilds from the job's plain-text settings; every section has a reader."""
    readers: dict[str, str] = {}
    for p, secs in READS.items():  # the first planner that reads it (sumo for sim: its own clock)
        for sec in secs:
            readers.setdefault(sec, p)
    assert set(readers) == set(DRIVE_SECTIONS)
    for key in known_keys(DRIVE_SECTIONS):
        section = key.split(".")[0]
        want = _first_valid(DRIVE_SECTIONS, key)
        if key == "sim.step_length":
            want = 0.05  # a step the clock can run at (0.5 s plans, 0.1 s sweeps)
        item = f"{key}={to_text(want)}"
        sections = resolve(readers[section], [item])
        items = job_items(sections, [item])
        assert items == (item,) and isinstance(items, tuple), key
        assert _get(job_sections(items), key) == want, key
    # one item per key, the later wins, the value written back as it was read
    s = resolve("pdm", ["pdm.weight_ttc=3", "sim.collision_margin=0.10", "pdm.weight_ttc=4"])
    assert job_items(s, ["pdm.weight_ttc=3", "sim.collision_margin=0.10", "pdm.weight_ttc=4"]) == (
        "pdm.weight_ttc=4.0", "sim.collision_margin=0.1")
    assert job_items(s, ["pdm.weight_ttc=3", "sim.collision_margin=0.10"], only=READS["sumo"]) == (
        "sim.collision_margin=0.1",)
    assert canonical_items(s, []) == ()


def test_drive_refuses_settings_its_planner_does_not_read():
    with pytest.raises(UserError, match=r"^--set pdm.weight_ttc=3: --planner acc does not read the pdm "
                                        r"section \(it reads: idm, tracker, sim, loop\)"):
        resolve("acc", ["pdm.weight_ttc=3"])
    with pytest.raises(UserError, match=r"^--set guard.margin_lon=1: --no-guard turns the guard off"):
        resolve("nmp", ["guard.margin_lon=1"], guard=False)
    with pytest.raises(UserError, match=r"^--set sim.step_length=0.3: sweep_dt: must be >= sim_dt"):
        resolve("pdm", ["sim.step_length=0.3"])
    with pytest.raises(UserError, match=r"^--set sim.step_length=0.05: --planner nmp steps SUMO at its "
                                        r"checkpoint's preset"):
        resolve("nmp", ["sim.step_length=0.05"])
    assert resolve("nmp", ["guard.margin_lon=1"])["guard"].margin_lon == 1.0
    with pytest.raises(UserError, match=r"^--set: guard.emergency_decel 8 m/s\^2 must exceed the sampler's "
                                        r"hardest braking, -sampler.min_accel = 9 m/s\^2"):
        resolve("nmp", ["sampler.min_accel=-9"])
    assert resolve("nmp", ["sampler.min_accel=-9"], guard=False)["sampler"].min_accel == -9.0
    with pytest.raises(UserError, match=r"^--set sampler.p_straight=0.3: --planner pdm does not read the sampler"):
        resolve("pdm", ["sampler.p_straight=0.3"])


def test_make_planner_builds_the_planners_from_the_jobs_settings():
    from nmp_sumo.closedloop.planners import make_planner
    from nmp_sumo.model.checkpoint import load_checkpoint
    from nmp_sumo.model.shipped import shipped_checkpoint
    from nmp_sumo.sensors.hdmap.vector import load_vector_map
    from nmp_sumo.sim.scenarios import spec_for_scenario

    vm = load_vector_map(spec_for_scenario("traffic_light", 0).inputs.net)
    items = ("idm.headway=2.5", "pdm.weight_ttc=7.0", "sim.step_length=0.05")
    pdm = make_planner("pdm", None, vm, overrides=items).planner
    assert (pdm.cfg.weight_ttc, pdm.idm.headway, pdm.rollout_dt) == (7.0, 2.5, 0.05)
    acc = make_planner("acc", None, vm, overrides=items[:1]).planner
    assert (acc.cfg.headway, acc.rollout_dt) == (2.5, 0.1)  # the default sim step
    nmp = make_planner("nmp", None, vm, overrides=("guard.margin_lon=1.0",)).planner
    det = load_checkpoint(shipped_checkpoint())[2].det_threshold
    assert nmp.guard == GuardConfig(score_threshold=det, margin_lon=1.0) and det != GuardConfig().score_threshold
    assert make_planner("nmp", None, vm).planner.guard == GuardConfig(score_threshold=det)
    # the sampler section reaches the candidates of nmp (and its guard's emergency pass) and manual
    s_items = ("sampler.max_accel=2.0", "sampler.min_accel=-4.0")
    nmp = make_planner("nmp", None, vm, overrides=s_items).planner
    assert (nmp.sampler.max_accel, nmp.sampler.min_accel) == (2.0, -4.0)
    assert nmp.collision_guard.emergency_sampler.max_accel == -4.0
    guarded = make_planner("nmp", None, vm, overrides=s_items + ("guard.margin_lon=1.0",)).planner
    assert guarded.sampler.max_accel == 2.0 and guarded.guard.margin_lon == 1.0
    assert make_planner("manual", None, vm, overrides=s_items).planner.sampler.max_accel == 2.0


def test_drive_bad_set_items_are_one_line_errors_from_the_real_cli(tmp_path):
    out = tmp_path / "drive"
    dr = ["drive", "--planner", "pdm", "--scenario", "traffic_light", "--episodes", "1", "--seed", "0",
          "--out", str(out), "--no-reference", "--steps", "20"]
    # (a bad type, a section no planner reads and one this planner does not: resolve's tests above)
    assert_one_line_error(_cli(*dr, "--set", "pdm.weight_tt=3"), "--set pdm.weight_tt=3",
                          "unknown key 'pdm.weight_tt'", "pdm.weight_ttc")
    assert_one_line_error(_cli(*dr, "--set", "loop.replan_hz=5", "--set", "idm.headway=0"),
                          "--set idm.headway=0", "headway: must be > 0")
    assert not out.exists()


def test_drive_set_changes_the_episode_records_it_and_refuses_another_set_on_resume(tmp_path, capsys):
    """A pdm episode with its proposals slowed to 0.2 of the advisory speed drives less far than
    the default one; the episode line and config.json say what it ran with; a second run into the
    folder with other settings is refused before any episode, the same settings are accepted."""
    steps = 80  # 1 s of SUMO driving, then 7 s of pdm
    default = run_job(Job("pdm", None, "traffic_light", 0, steps=steps))
    assert default["status"] == "ok" and "set" not in default, default.get("reason")
    out = tmp_path / "tl"
    args = ["--planner", "pdm", "--scenario", "traffic_light", "--episodes", "1", "--seed", "0",
            "--out", str(out), "--no-reference", "--workers", "1", "--steps", str(steps), "--json"]
    assert drive_main([*args, "--set", "pdm.speed_fractions=0.2", "--set", "sim.collision_margin=0.0"]) == 0
    line = json.loads((out / "episodes" / "pdm" / "traffic_light.jsonl").read_text())
    assert line["set"] == ["pdm.speed_fractions=0.2", "sim.collision_margin=0.0"]
    slow, fast = line["metrics"]["progress"], default["metrics"]["progress"]
    assert fast > 10.0 and slow < 0.6 * fast, (slow, fast)
    # the tracker section reaches the ego's tracker: capped at 2 m/s, the ego covers less ground
    capped = run_job(Job("pdm", None, "traffic_light", 0, steps=steps, overrides=("tracker.max_speed=2.0",)))
    assert capped["status"] == "ok" and capped["set"] == ["tracker.max_speed=2.0"]
    assert capped["metrics"]["progress"] < min(0.6 * fast, default["metrics"]["progress"] - 5.0), capped["metrics"]
    rec = read_config(out)
    assert set(rec) == set(DRIVE_SECTIONS) and rec["pdm"]["speed_fractions"] == [0.2]
    assert {k: v for k, v in rec.items() if k != "pdm"} == resolved_config(
        {k: v for k, v in DRIVE_SECTIONS.items() if k != "pdm"})
    capsys.readouterr()

    assert drive_main([*args, "--set", "pdm.speed_fractions=0.4"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("error: --set pdm.speed_fractions: "), err
    assert "pdm.speed_fractions=0.2 (its config.json), this run has pdm.speed_fractions=0.4" in err[0]
    assert drive_main(args) == 2  # no --set is the defaults: different too
    assert "pdm.speed_fractions=0.2" in capsys.readouterr().err
    assert read_config(out)["pdm"]["speed_fractions"] == [0.2]  # left as it was
    check_config(out, resolve("pdm", ["pdm.speed_fractions=0.20", "sim.collision_margin=0"]))  # the same
    assert differing_keys(rec, resolved_config(DRIVE_SECTIONS)) == [
        ("pdm.speed_fractions", [0.2], list(PDMConfig().speed_fractions))]


def test_the_manual_cost_baseline_draws_from_the_given_sampler():
    """With every candidate at constant speed (accelerations pinned to 0) and straight, the
    Manual-cost plan on an empty road is the constant-speed line x = v t."""
    import numpy as np

    from nmp_sumo.config import get_preset
    from nmp_sumo.model.baselines.manual_cost import plan_manual
    from nmp_sumo.model.sampler import SamplerConfig

    pr = get_preset("cpu")
    road = np.ones((pr.grid.H, pr.grid.W), bool)
    flat = SamplerConfig(min_accel=0.0, max_accel=0.0, p_straight=1.0, p_circle=0.0)
    pl, _ = plan_manual(road, np.zeros((0, pr.time.num_plan_steps, 5)), np.zeros(0), 8.0, 0.0, pr.grid,
                        pr.time, 200, 3, sampler=flat)
    t = pr.time.plan_dt * np.arange(len(pl.xy))  # the plan starts at t = 0
    np.testing.assert_allclose(pl.xy[:, 0], 8.0 * t, atol=1e-3)
    np.testing.assert_allclose(pl.xy[:, 1], 0.0, atol=1e-3)
    default, _ = plan_manual(road, np.zeros((0, pr.time.num_plan_steps, 5)), np.zeros(0), 8.0, 0.0, pr.grid,
                             pr.time, 200, 3)
    assert not np.allclose(default.xy[:, 0], 8.0 * t, atol=1e-3)  # the default sampler accelerates
