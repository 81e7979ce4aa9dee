"""Open-loop evaluation: ``nmp-sumo eval`` -- the paper's tables 1-4 and figure 4 on one split.

    nmp-sumo eval --checkpoint runs/cpu/last.pt [--checkpoint runs/ego/last.pt ...] \\
        --data DATA --split test --out REPORT [--acc] [--manual] [--max-samples N] \\
        [--plan-samples 10000] [--figures 12] [--seed 0] [--set sampler.max_accel=3 ...]

``--checkpoint`` takes any checkpoint of ``nmp-sumo train``: the NMP and its ablations
(``--set detection_only=true`` ... : Table 2's models 1-5) and the learned baselines
(``--model ego-motion`` / ``--model il``); the kind comes from the file.  ``--acc`` adds the ACC
baseline (:class:`nmp_sumo.planning.acc.ACCPlanner`, driven from the logged ground truth: needs a
dataset directory), ``--manual`` the Manual-cost baseline on the detections of the first NMP
checkpoint that has a perception head.  ``--data synthetic:N`` evaluates on synthetic samples
(tests only).

``--set section.key=value`` sets any field of the ``eval`` (:class:`EvalConfig`), ``sampler``
(:class:`nmp_sumo.model.sampler.SamplerConfig`) or ``detection``
(:class:`nmp_sumo.model.decode.DetectionConfig`) section; ``REPORT/config.json`` records all three.

Writes ``REPORT/tables.md`` (every table, with the paper's numbers in a separate column group),
``REPORT/table{1,2,3,4}_*.csv``, ``REPORT/results.json`` and ``REPORT/figures/*.png`` (figure 4:
samples with a red light, a queue and a left turn first, then evenly spread ones).

Plans of the NMP and of Manual cost for sample ``i`` use the same sampler seed
``(seed, i)``, so they choose among the same candidates.
"""

from __future__ import annotations

import argparse
import dataclasses
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import torch

from nmp_sumo.model.baselines.manual_cost import ManualCostConfig, fill_boxes, plan_manual, road_mask
from nmp_sumo.config import Preset, get_preset
from nmp_sumo import jsonio
from nmp_sumo.errors import UserError
from nmp_sumo.fileio import atomic_write_text
from nmp_sumo.settings import apply_overrides, write_config
from nmp_sumo.evaluation import report as rp
from nmp_sumo.evaluation.detection import DetectionAccumulator, OrientationAccumulator
from nmp_sumo.model.decode import DetectionConfig, decode_detections
from nmp_sumo.evaluation.figures import figure4, tags
from nmp_sumo.sensors.hdmap.channels import ROUTE
from nmp_sumo.sensors.renderer import map_channel
from nmp_sumo.evaluation.forecasting import ForecastAccumulator
from nmp_sumo.dataset.maneuvers import classify_maneuver
from nmp_sumo.evaluation.maneuvers import ManeuverAccumulator, leaves_route, reaches_junction
from nmp_sumo.evaluation.planning_metrics import LaneFn, PlanningAccumulator
from nmp_sumo.geometry import ego_to_world, world_to_ego
from nmp_sumo.sensors.lidar.viz import save_png
from nmp_sumo.dataset.loader import RuleContext
from nmp_sumo.dataset.rules import queries_for
from nmp_sumo.dataset.sample import Sample, SampleDataset, SyntheticDataset, collate
from nmp_sumo.model.precision import PRECISIONS, autocast, check_precision
from nmp_sumo.model.sampler import SamplerConfig, plan
from nmp_sumo.model.config import TrainConfig
from nmp_sumo.model.checkpoint import check_dataset, in_channels, load_checkpoint, predict_positions, select_channels
from nmp_sumo.training.cli import synthetic_count

SPLITS = ("train", "val", "test", "all")


class CostContrast:
    """A diagnostic of the learned cost volume (not one of the paper's tables).  At each output
    time ``t > 0``: the mean cost over the pixels inside the other vehicles' ground-truth boxes at
    ``t``, minus the mean cost over the free road (road / route pixels outside every box), per
    sample.  The max-margin loss with its collision penalty should make it positive: a cost
    volume that charges for being where another vehicle will be."""

    def __init__(self, plan_times) -> None:
        self.times = tuple(float(t) for t in plan_times)
        self.diffs: dict[float, list[float]] = {t: [] for t in self.times[1:]}

    def add(self, cost: np.ndarray, boxes: np.ndarray, valid: np.ndarray, road: np.ndarray,
            grid) -> None:
        """``cost (T, H, W)``, ``boxes (K, T, 5)`` / ``valid (K, T)`` (ego frame), ``road (H, W)``."""
        boxes, valid = np.asarray(boxes), np.asarray(valid)
        if len(boxes) == 0:
            return
        for k, t in enumerate(self.times[1:], start=1):
            b = boxes[valid[:, k], k]
            if len(b) == 0:
                continue
            occ = fill_boxes(np.zeros(road.shape, bool), b, grid)
            free = road & ~occ
            if occ.any() and free.any():
                self.diffs[t].append(float(cost[k][occ].mean() - cost[k][free].mean()))

    def result(self) -> dict[float, tuple[float | None, float | None, int]]:
        """{t: (mean difference, share of samples where it is > 0, samples)}."""
        out = {}
        for t, d in self.diffs.items():
            a = np.asarray(d, np.float64)
            out[t] = (float(a.mean()) if len(a) else None, float((a > 0).mean()) if len(a) else None, len(a))
        return out


@dataclass
class Method:
    """One row of the tables: a model (or rule) and its accumulators."""

    name: str
    kind: str  # "nmp", "ego-motion", "il", "manual" or "acc"
    paper_name: str | None  # its row in the paper's tables
    planning: PlanningAccumulator
    model: torch.nn.Module | None = None
    preset: Preset | None = None
    cfg: TrainConfig | None = None
    detection: DetectionAccumulator | None = None
    forecast: ForecastAccumulator | None = None
    ablation: str | None = None  # Table 2's row for NMP checkpoints
    failures: int = 0  # plans that raised (ACC) and were replaced by a brake-to-stop
    cost_contrast: CostContrast | None = None  # NMP models with a cost volume
    orientation: OrientationAccumulator | None = None  # perceiving NMP models
    maneuvers: ManeuverAccumulator = field(default_factory=ManeuverAccumulator)  # junction samples

    @property
    def plans(self) -> bool:
        return not (self.cfg is not None and self.cfg.detection_only)

    @property
    def perceives(self) -> bool:
        return self.kind == "nmp" and not self.cfg.planning_only


@dataclass(frozen=True)
class EvalConfig:
    """The ``eval`` section of ``nmp-sumo eval``; the sampler's and the detector's settings are
    the ``sampler`` and ``detection`` sections (:func:`eval_sections`)."""

    plan_samples: int = 10_000  # sampler candidates per plan
    seed: int = 0
    batch_size: int = 8
    max_samples: int = 0  # 0 = the whole split
    figures: int = 12
    precision: str = "auto"  # the networks' precision (nmp_sumo.model.precision)

    def __post_init__(self) -> None:
        check_precision(self.precision)
        for name in ("plan_samples", "batch_size"):
            if getattr(self, name) < 1:
                raise ValueError(f"{name}: must be >= 1, got {getattr(self, name)}")
        for name in ("max_samples", "figures"):
            if getattr(self, name) < 0:
                raise ValueError(f"{name}: must be >= 0, got {getattr(self, name)}")


def ablation_id(cfg: TrainConfig) -> str:
    """Table 2's row of an NMP run config."""
    if cfg.detection_only:
        return "Model 1 (det only)"
    if cfg.planning_only:
        return "Model 2 (plan only)"
    if cfg.input_sweeps and cfg.input_sweeps < get_preset(cfg.preset).time.num_sweeps:
        return "Model 3 (5 sweeps)"
    if not cfg.loss.use_gamma:
        return "Model 4 (no gamma)"
    return "Model 5 (full)"


def plan_seed(seed: int, index: int) -> int:
    return int(np.random.SeedSequence([seed, 7, index]).generate_state(1)[0])


# --- loading ----------------------------------------------------------------------------------

def load_methods(paths: list[str], labels: list[str], ds: SampleDataset, acc: bool,
                 manual: bool) -> list[Method]:
    """Checkpoints -> methods (checked against the dataset), plus ACC / Manual cost."""
    methods: list[Method] = []
    names = {"ego-motion": "Ego-motion", "il": "IL"}
    for k, p in enumerate(paths):
        model, preset, cfg, step = load_checkpoint(p)
        check_dataset(ds, preset, f"checkpoint {p}")
        if cfg.model != "ego-motion":
            want = in_channels(preset, ds.map_channels)
            if model.in_channels != want:
                raise UserError(f"checkpoint {p}: {model.in_channels} input channels, the dataset "
                                f"gives {want} ({ds.map_channels} map channels)")
        # a --label is the row's name; without one: the kind and where the checkpoint lives
        kind_name = "NMP" if cfg.model == "nmp" else names[cfg.model]
        label = labels[k] if k < len(labels) else f"{kind_name} {Path(p).parent.name}/{Path(p).stem}"
        times = preset.time.plan_times
        if cfg.model == "nmp":
            ab = ablation_id(cfg)
            m = Method(label, "nmp", "Ours-NMP" if ab.startswith("Model 5") else None,
                       PlanningAccumulator(times), model, preset, cfg,
                       DetectionAccumulator(),
                       ForecastAccumulator(len(times), score_threshold=cfg.det_threshold), ab,
                       cost_contrast=None if cfg.detection_only else CostContrast(times),
                       orientation=(None if cfg.planning_only
                                    else OrientationAccumulator(score_threshold=cfg.det_threshold)))
        else:
            m = Method(label, cfg.model, names[cfg.model],
                       PlanningAccumulator(times), model, preset, cfg)
        methods.append(m)
    times = ds.time.plan_times
    if acc:
        if not hasattr(ds, "world_state"):
            raise UserError("--acc: the ACC baseline drives from the logged ground truth; it needs a "
                            "dataset directory, not synthetic data")
        methods.append(Method("ACC", "acc", "ACC", PlanningAccumulator(times)))
    if manual:
        src = next((m for m in methods if m.kind == "nmp" and m.perceives), None)
        if src is None:
            raise UserError("--manual: the Manual-cost baseline needs the detections of an NMP "
                            "checkpoint with a perception head (--checkpoint)")
        methods.append(Method("Manual Cost", "manual", "Manual Cost", PlanningAccumulator(times),
                              src.model, src.preset, src.cfg))
    if not methods:
        raise UserError("nothing to evaluate: give --checkpoint, --acc or --manual")
    return methods


def open_split(spec: str, split: str, preset: Preset) -> SampleDataset:
    """``synthetic:N`` or a dataset directory's split."""
    if split not in SPLITS:
        raise UserError(f"--split: expected one of {', '.join(SPLITS)}, got {split!r}")
    if spec.startswith("synthetic:"):
        n = synthetic_count(spec, minimum=0)
        ds = SyntheticDataset(preset, max(n, 1), seed=1000 + SPLITS.index(split))
        if n == 0:
            ds.length = 0  # an empty split, for the marked empty rows
        return ds
    if not Path(spec).is_dir():
        raise UserError(f"--data: {spec!r} is neither a dataset directory nor synthetic:N")
    from nmp_sumo.dataset import open_dataset

    return open_dataset(spec, split, preset)


# --- per-sample work --------------------------------------------------------------------------

def junction_maneuver(sample: Sample) -> str | None:
    """The manoeuvre (left / right / straight) of a sample whose demonstration reaches a junction
    within the horizon; None otherwise or without a map (:mod:`nmp_sumo.evaluation.maneuvers`)."""
    ctx = sample.violation_context
    if not isinstance(ctx, RuleContext):
        return None
    kind = classify_maneuver(sample.demo)
    if kind is None or not reaches_junction(sample.demo, ctx.pose, queries_for(ctx.net)):
        return None
    return kind


def route_of(sample: Sample) -> np.ndarray:
    """The route channel ``(H, W)`` of a sample's map (:func:`nmp_sumo.sensors.renderer.map_channel`)."""
    return map_channel(sample.inputs, ROUTE)


def lane_fn_for(sample: Sample) -> LaneFn | None:
    """The solid-yellow test of a dataset sample (its net and ego pose), None without a map."""
    ctx = sample.violation_context
    if not isinstance(ctx, RuleContext):
        return None
    q = queries_for(ctx.net)
    pose = np.asarray(ctx.pose, np.float64)

    def touches(fp: np.ndarray) -> np.ndarray:
        w = np.array(fp, np.float64)
        w[:, :2] = ego_to_world(fp[:, :2], pose[:2], pose[2])
        w[:, 4] = fp[:, 4] + pose[2]
        return q.touches_solid_yellow(w)
    return touches


class _ACC:
    """ACC plans for dataset samples: a :class:`PlannerInput` rebuilt from the episode log."""

    def __init__(self, ds) -> None:
        self.ds = ds
        self._planners: dict[str, object] = {}

    def plan(self, sample: Sample, time) -> tuple[np.ndarray, bool]:
        from nmp_sumo.sensors.hdmap.vector import load_vector_map
        from nmp_sumo.planning.acc import ACCPlanner
        from nmp_sumo.planning.base import PlannerInput
        from nmp_sumo.planning.fallback import brake_to_stop
        from nmp_sumo.sim.state import EgoState

        episode, step, vid = sample.key
        net = str(self.ds.net(sample.key))
        planner = self._planners.get(net)
        if planner is None:
            planner = self._planners[net] = ACCPlanner(load_vector_map(net))
        planner.reset()
        ws = self.ds.world_state(sample.key)
        a = ws.actors
        i = int(np.nonzero(a.ids == vid)[0][0])
        route = tuple(self.ds.log(episode).meta.get("routes", {}).get(vid, ()))
        edge = str(a.lane[i]).rsplit("_", 1)[0]
        ridx = route.index(edge) if edge in route else 0
        v = float(a.speed[i])
        ego = EgoState(vid, float(a.x[i]), float(a.y[i]), float(a.heading[i]), v, float(a.accel[i]),
                       float(a.yaw_rate[i]), float(sample.init_curvature), float(a.length[i]),
                       float(a.width[i]), str(a.lane[i]), route, ridx, "external")
        ws = dataclasses.replace(ws, ego=ego, ego_index=i)
        hist = np.repeat(np.array([[ego.x, ego.y, ego.heading]]), time.num_sweeps, 0)
        inp = PlannerInput(ws.time, ego, ws, route, hist, None, time.horizon, time.plan_dt)
        failed = False
        try:
            pt = planner.plan(inp)
            if not pt.is_valid() or len(pt.t) != time.num_plan_steps:
                raise ValueError("invalid plan")
        except Exception as e:  # noqa: BLE001 - a failed plan is counted, never a crashed evaluation
            pt, failed = brake_to_stop(inp, f"{type(e).__name__}: {e}"), True
        xy = world_to_ego(np.asarray(pt.xy), np.array([ego.x, ego.y]), ego.heading)
        return xy, failed


def evaluate(ds: SampleDataset, methods: list[Method], cfg: EvalConfig,
             device: torch.device | None = None, detection: DetectionConfig = DetectionConfig(),
             sampler: SamplerConfig = SamplerConfig()) -> dict:
    """Run every method over the split (or its first ``max_samples``); returns the results and
    the figure data (``{"figures": [(index, tags)], ...}``).  ``detection`` decodes the NMP's
    detections, ``sampler`` draws the candidate trajectories of the NMP and the Manual-cost baseline."""
    device = device or torch.device("cuda" if torch.cuda.is_available() else "cpu")
    for m in methods:
        if m.model is not None:
            m.model.to(device).eval()
    n = len(ds) if not cfg.max_samples else min(len(ds), cfg.max_samples)
    acc_planner = _ACC(ds) if any(m.kind == "acc" for m in methods) else None
    g, tc = ds.grid, ds.time
    tagged: dict[str, list[int]] = {"red_light": [], "queue": [], "left_turn": []}
    from tqdm import tqdm

    bar = tqdm(total=n, unit="sample", desc="eval", dynamic_ncols=True, disable=None)
    for start in range(0, n, cfg.batch_size):
        bar.update(min(n, start + cfg.batch_size) - start)
        idx = list(range(start, min(n, start + cfg.batch_size)))
        samples = [ds[i] for i in idx]
        batch = collate(list(zip(idx, samples))).to(device)
        # the route / drivable area of each sample, for Manual cost and the cost diagnostic
        roads = ([road_mask(s.inputs[s.inputs.shape[0] - ds.map_channels:]) for s in samples]
                 if any(m.kind in ("nmp", "manual") and m.plans for m in methods) else None)
        dets_of: dict[int, list] = {}
        maneuver_of = [junction_maneuver(s) for s in samples]
        for mi, m in enumerate(methods):
            if m.kind in ("nmp", "ego-motion", "il"):
                p = m.preset
                x = select_channels(batch.inputs, p.grid.Z, p.time.num_sweeps, ds.map_channels)
            with torch.no_grad():
                if m.kind == "nmp":
                    with autocast(cfg.precision, device):
                        out = m.model(x)
                    out = out.float()
                    # a planning-only ablation has no trained perception: decoding its untrained
                    # scores would spend minutes in NMS for numbers nobody reads
                    dets = decode_detections(out, g, detection) if m.perceives else None
                    dets_of[id(m.model)] = dets
                    cost = out.cost.float().cpu()
                elif m.kind in ("ego-motion", "il"):
                    pred = predict_positions(m.model, m.kind, x, batch.ego_past).cpu().numpy()
            for j, (i, s) in enumerate(zip(idx, samples)):
                if m.kind == "nmp" and m.perceives:
                    m.detection.add(dets[j].boxes[:, 0], dets[j].scores, s.gt_boxes, s.gt_valid,
                                    s.gt_points)
                    m.forecast.add(dets[j].boxes, dets[j].scores, s.gt_boxes, s.gt_valid, s.gt_points)
                    if m.orientation is not None:
                        m.orientation.add(dets[j].boxes[:, 0], dets[j].scores, s.gt_boxes, s.gt_valid,
                                          s.gt_points)
                if not m.plans:
                    continue
                if m.kind == "nmp":
                    xy = plan(cost[j], s.init_speed, s.init_curvature, g, tc, cfg.plan_samples,
                              plan_seed(cfg.seed, i), sampler).xy
                    m.cost_contrast.add(cost[j].numpy(), s.gt_boxes, s.gt_valid, roads[j], g)
                elif m.kind in ("ego-motion", "il"):
                    xy = pred[j]
                elif m.kind == "manual":
                    d = dets_of[id(m.model)][j]
                    xy = plan_manual(roads[j], d.boxes, d.scores, s.init_speed, s.init_curvature, g, tc,
                                     cfg.plan_samples, plan_seed(cfg.seed, i),
                                     ManualCostConfig(score_threshold=m.cfg.det_threshold),
                                     sampler=sampler)[0].xy
                else:
                    xy, failed = acc_planner.plan(s, tc)
                    m.failures += int(failed)
                m.planning.add(xy, s.demo, s.gt_boxes, s.gt_valid, s.ego_size, lane_fn_for(s))
                if maneuver_of[j] is not None:
                    m.maneuvers.add(maneuver_of[j], xy, s.demo, leaves_route(xy, route_of(s), g))
        for i, s in zip(idx, samples):
            for t in tags(s.inputs, s.gt_boxes, s.gt_valid, s.demo, ds.map_channels, g):
                tagged[t].append(i)
    bar.close()
    return {"num_samples": n, "tagged": tagged}


# --- report -----------------------------------------------------------------------------------

def _vals(d: dict, times) -> list:
    return [d.get(t) for t in times]


def build_tables(methods: list[Method], plan_times) -> list[tuple[str, rp.Table]]:
    t3, t4, t1, t2 = rp.planning_table(), rp.detection_table(), rp.forecast_table(), rp.ablation_table()
    to, tm, ta = rp.orientation_table(), rp.maneuver_table(), rp.ahead_table()
    order = {"ego-motion": 0, "il": 1, "acc": 2, "manual": 3, "nmp": 4}
    for m in sorted(methods, key=lambda m: order[m.kind]):
        pr = m.planning.result() if m.plans else None
        row = ([None] * 12 if pr is None else
               _vals(pr["l2"], (1.0, 2.0, 3.0)) + _vals(pr["collision"], (0.5, 1.0, 1.5, 2.0, 2.5, 3.0))
               + _vals(pr["lane"], (1.0, 2.0, 3.0)))
        t3.add(m.name + (f" ({m.failures} failed plans braked)" if m.failures else ""),
               m.paper_name if m.plans else None, row)
        if m.plans:
            mr = m.maneuvers.result()
            tm.add(m.name, None, [v for k in ("left", "right", "straight")
                                  for v in (mr[k]["n"], mr[k]["l2_end"], mr[k]["left_route"])])
        if m.kind != "nmp":
            continue
        ap = m.detection.mean_ap() if m.perceives else {}
        fr = m.forecast.result(plan_times) if m.perceives else {}
        if m.perceives:
            t4.add(m.name, m.paper_name, _vals(ap, (0.5, 0.6, 0.7, 0.8, 0.9)))
            t1.add(m.name, m.paper_name, sum((_vals(fr[k], (0.0, 1.0, 2.0, 3.0))
                                              for k in ("along", "across", "l1", "l2")), []))
        if m.orientation is not None:
            to.add(m.name, None, [v for b in m.orientation.result()
                                  for v in ((None if b["matched"] is None else 100 * b["matched"]),
                                            b["median_error"])])
            ta.add(m.name, None, [v for b in m.orientation.ahead_result()
                                  for v in (b["vehicles"], None if b["matched"] is None else 100 * b["matched"])])
        t2.add(f"{m.ablation}: {m.name}", m.ablation,
               [ap.get(0.5), ap.get(0.7)] + (_vals(fr["l2"], (1.0, 2.0, 3.0)) if fr else [None] * 3)
               + (row[4:5] + row[6:7] + row[8:9] + row[9:12] if pr is not None else [None] * 6))
    return [("table3_planning", t3), ("table4_detection", t4), ("table1_forecasting", t1),
            ("table2_ablation", t2), ("orientation", to), ("vehicles_ahead", ta), ("junction_maneuvers", tm)]


def write_report(out: Path, methods: list[Method], res: dict, plan_times, header: str) -> Path:
    out.mkdir(parents=True, exist_ok=True)
    tables = build_tables(methods, plan_times)
    n = res["num_samples"]
    md = ["# Open-loop evaluation", "", header, "",
          f"Samples evaluated: **{n}**" + ("  (EMPTY SPLIT: every cell is marked —)" if n == 0 else ""),
          ""]
    for name, t in tables:
        md.append(t.markdown())
        atomic_write_text(out / f"{name}.csv", t.csv())
    contrast = [(m, m.cost_contrast.result()) for m in methods if m.cost_contrast is not None]
    if contrast:
        ts = [t for t in contrast[0][1] if t in (1.0, 2.0, 3.0)]
        md += ["### Learned cost at other vehicles (diagnostic)", "",
               "Mean cost inside the other vehicles' ground-truth boxes at t minus the mean cost on the "
               "free road around them, per sample; positive = the cost volume charges for being where "
               "another vehicle will be. In brackets: the share of samples where it is positive.", "",
               "| model | " + " | ".join(f"{t:g} s" for t in ts) + " | samples |",
               "|---|" + "---:|" * (len(ts) + 1)]
        for m, r in contrast:
            cells = [("—" if r[t][0] is None else f"{r[t][0]:+.2f} ({100 * r[t][1]:.0f} %)") for t in ts]
            md.append(f"| {m.name} | " + " | ".join(cells) + f" | {r[ts[-1]][2] if ts else 0} |")
        md.append("")
    # the best-F1 threshold of each perceiving NMP (matching every detection: computed once)
    op_of = {id(m): m.detection.operating_point(0.5) for m in methods if m.kind == "nmp" and m.perceives}
    ops = [(m, op_of[id(m)]) for m in methods if id(m) in op_of]
    if ops:
        md += ["### Detector operating point (IoU 0.5)", "",
               "Table 1 and Manual cost keep the detections at least as probable as the checkpoint's "
               "`det_threshold`; the threshold of highest F1 on this split is the one to export "
               "(`export_checkpoint(..., det_threshold=...)`) after an evaluation on a validation split.", "",
               "| model | det_threshold | best-F1 threshold | precision | recall | F1 |",
               "|---|---:|---:|---:|---:|---:|"]
        for m, op in ops:
            md.append(f"| {m.name} | {m.cfg.det_threshold:.3f} | " + (
                "— | — | — | — |" if op is None else
                f"{op['threshold']:.3f} | {op['precision']:.3f} | {op['recall']:.3f} | {op['f1']:.3f} |"))
        md.append("")
    atomic_write_text(out / "tables.md", "\n".join(md))
    raw = {"num_samples": n, "methods": {}}
    for m in methods:
        raw["methods"][m.name] = {
            "kind": m.kind, "planning": {k: {str(t): v for t, v in d.items()}
                                         for k, d in m.planning.result().items()} if m.plans else None,
            "map": ({str(t): v for t, v in m.detection.mean_ap().items()} if m.perceives else None),
            "forecast": ({k: {str(t): v for t, v in d.items()}
                          for k, d in m.forecast.result(plan_times).items()} if m.perceives else None),
            "orientation": m.orientation.result() if m.orientation is not None else None,
            "vehicles_ahead": m.orientation.ahead_result() if m.orientation is not None else None,
            "failed_plans": m.failures,
            "det_threshold": m.cfg.det_threshold if m.cfg is not None else None,
            "operating_point": op_of.get(id(m))}
    atomic_write_text(out / "results.json", jsonio.dumps(raw, indent=1))
    return out / "tables.md"


def pick_figures(tagged: dict[str, list[int]], n: int, count: int) -> list[tuple[int, str]]:
    """Up to ``count`` ``(index, why)``: a red light, a queue and a left turn first (up to a third
    of the count each, evenly spread), then evenly spaced samples."""
    chosen: dict[int, str] = {}
    for tag in ("red_light", "queue", "left_turn"):
        cand = tagged.get(tag, [])
        k = min(len(cand), max(1, count // 4))
        for i in np.linspace(0, len(cand) - 1, k).round().astype(int) if k else []:
            if len(chosen) < count:
                chosen.setdefault(cand[i], tag)
    for i in np.linspace(0, max(n - 1, 0), count).round().astype(int) if n else []:
        if len(chosen) >= count:
            break
        chosen.setdefault(int(i), "spread")
    return sorted(chosen.items())


def draw_figures(out: Path, ds: SampleDataset, methods: list[Method], picks, cfg: EvalConfig,
                 detection: DetectionConfig = DetectionConfig(),
                 sampler: SamplerConfig = SamplerConfig()) -> int:
    """Figure 4 for the first planning NMP checkpoint at the picked samples."""
    m = next((m for m in methods if m.kind == "nmp" and m.plans), None)
    if m is None or not picks:
        return 0
    (out / "figures").mkdir(parents=True, exist_ok=True)
    dev = next(m.model.parameters()).device
    g, tc = ds.grid, ds.time
    for i, why in picks:
        s = ds[i]
        b = collate([(i, s)]).to(dev)
        x = select_channels(b.inputs, m.preset.grid.Z, m.preset.time.num_sweeps, ds.map_channels)
        with torch.no_grad(), autocast(cfg.precision, dev):
            o = m.model(x)
        o = o.float()
        det = decode_detections(o, g, detection)[0]
        cost = o.cost[0].float().cpu()
        pl = plan(cost, s.init_speed, s.init_curvature, g, tc, cfg.plan_samples, plan_seed(cfg.seed, i),
                  sampler)
        keep = det.scores >= m.cfg.det_threshold if m.perceives else np.zeros(len(det), bool)
        img = figure4(s.inputs, g, tc.num_sweeps, ds.map_channels, pl.xy, s.demo, cost.numpy(),
                      det.boxes[keep], tc.plan_times, f"#{i} {why} {s.key} - {m.name}", s.ego_size)
        save_png(out / "figures" / f"sample_{i:06d}_{why}.png", img)
    return len(picks)


def eval_sections(cfg: EvalConfig = EvalConfig()) -> dict:
    """The configs ``nmp-sumo eval --set section.key=value`` reaches, by section name."""
    return {"eval": cfg, "sampler": SamplerConfig(), "detection": DetectionConfig()}


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="nmp-sumo eval", description=__doc__.splitlines()[0])
    p.add_argument("--checkpoint", action="append", default=[], metavar="CKPT",
                   help="a checkpoint of nmp-sumo train (NMP, ablation, ego-motion or IL); repeatable")
    p.add_argument("--label", action="append", default=[], help="row label of each --checkpoint, in order")
    p.add_argument("--data", required=True, help="dataset directory, or synthetic:N")
    p.add_argument("--split", default="test", choices=SPLITS)
    p.add_argument("--out", required=True, help="report directory")
    p.add_argument("--acc", action="store_true", help="add the ACC baseline")
    p.add_argument("--manual", action="store_true", help="add the Manual-cost baseline")
    p.add_argument("--max-samples", type=int, default=0, help="evaluate the first N samples (0 = all)")
    p.add_argument("--plan-samples", type=int, default=10_000, help="sampler candidates per plan")
    p.add_argument("--figures", type=int, default=12, help="figure-4 pictures to draw")
    p.add_argument("--batch-size", type=int, default=8)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--precision", default="auto", choices=PRECISIONS,
                   help="the networks' precision: auto = bf16 where the hardware has bf16 units")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="SECTION.KEY=VALUE",
                   help="a field of the eval, sampler or detection section: sampler.max_accel=3, "
                        "detection.nms_iou=0.2, eval.plan_samples=2000 (after the flags above)")
    args = p.parse_args(argv)
    try:
        cfg = EvalConfig(plan_samples=args.plan_samples, seed=args.seed, batch_size=args.batch_size,
                         max_samples=args.max_samples, figures=args.figures, precision=args.precision)
    except ValueError as e:
        raise UserError(str(e)) from None
    sections = apply_overrides(eval_sections(cfg), args.overrides)
    cfg, detection, sampler = sections["eval"], sections["detection"], sections["sampler"]
    if args.checkpoint:
        preset = load_checkpoint(args.checkpoint[0])[1]
    elif args.data.startswith("synthetic:"):
        raise UserError("--data synthetic:N needs a --checkpoint (it gives the preset)")
    else:
        preset = None
    ds = open_split(args.data, args.split, preset)
    methods = load_methods(args.checkpoint, args.label, ds, args.acc, args.manual)
    res = evaluate(ds, methods, cfg, detection=detection, sampler=sampler)
    out = Path(args.out)
    header = (f"`nmp-sumo eval {' '.join(argv if argv is not None else [])}`  \n"
              f"data `{args.data}` split `{args.split}`; sampler {cfg.plan_samples} candidates, "
              f"seed {cfg.seed}.  Definitions: docs/reference.md, section Open-loop metrics.")
    path = write_report(out, methods, res, ds.time.plan_times, header)
    nfig = draw_figures(out, ds, methods, pick_figures(res["tagged"], res["num_samples"], cfg.figures), cfg,
                        detection, sampler)
    write_config(out, sections)
    print(f"{res['num_samples']} samples; tables in {path}; {nfig} figures in {out / 'figures'}")
    return 0
