"""The tables as Markdown (laid out like the paper's tables) and CSV.

Every table has one row per method; its columns are our numbers and then, in a separate column
group, the paper's numbers for the method of the same name (``paper:`` columns).  Methods the
paper compares with that we do not run (FaF, IntentNet, PIXOR, MobileNet) appear with their
paper numbers only.  A cell without data -- an empty split, a split with no vehicles, a metric
that does not apply to the method -- is ``—`` in Markdown and empty in CSV, never NaN.
"""

from __future__ import annotations

import csv
import io
from dataclasses import dataclass, field

from nmp_sumo.evaluation.detection import AHEAD_BANDS, AHEAD_HALF_WIDTH, ORIENTATION_BINS

EMPTY = "—"

# --- the paper's numbers (section 4) ----------------------------------------------------------
PAPER_PLANNING = {  # Table 3: L2 1/2/3 s, collision 0.5..3.0 s, lane violation 1/2/3 s
    "Ego-motion": (0.281, 0.900, 2.025, 0.00, 0.01, 0.20, 0.54, 1.04, 1.81, 0.51, 2.72, 6.73),
    "IL": (0.231, 0.839, 1.923, 0.00, 0.01, 0.19, 0.55, 1.04, 1.72, 0.44, 2.63, 5.38),
    "ACC": (0.403, 1.335, 2.797, 0.05, 0.12, 0.27, 0.53, 1.18, 2.39, 0.24, 0.46, 0.64),
    "Manual Cost": (0.402, 1.432, 2.990, 0.00, 0.02, 0.09, 0.22, 0.79, 2.21, 0.39, 2.73, 5.02),
    "Ours-NMP": (0.314, 1.087, 2.353, 0.00, 0.01, 0.04, 0.09, 0.33, 0.78, 0.35, 0.77, 2.99),
}
PAPER_DETECTION = {  # Table 4: mAP at IoU 0.5..0.9 (pts >= 1)
    "MobileNet": (86.1, 78.3, 60.4, 27.5, 1.1),
    "FaF": (89.8, 82.5, 68.1, 35.8, 2.5),
    "IntentNet": (94.4, 89.4, 75.4, 43.5, 3.9),
    "Pixor": (93.4, 89.4, 78.8, 52.2, 7.6),
    "Ours-NMP": (94.2, 90.8, 81.1, 53.7, 7.1),
}
PAPER_FORECAST = {  # Table 1: along 0/1/2/3 s, across, L1, L2
    "FaF": (0.29, 0.49, 0.87, 1.52, 0.16, 0.23, 0.39, 0.58, 0.45, 0.72, 1.31, 2.14, 0.37, 0.60, 1.11, 1.82),
    "IntentNet": (0.23, 0.42, 0.79, 1.27, 0.16, 0.21, 0.32, 0.48, 0.39, 0.61, 1.09, 1.79, 0.32, 0.51, 0.93, 1.52),
    "Ours-NMP": (0.21, 0.37, 0.69, 1.15, 0.12, 0.16, 0.25, 0.37, 0.34, 0.54, 0.94, 1.52, 0.28, 0.45, 0.80, 1.31),
}
PAPER_ABLATION = {  # Table 2: mAP 0.5/0.7, prediction L2 1/2/3 s, collision 1/2/3 s, violation 1/2/3 s
    "Model 1 (det only)": (94.1, 81.3, 0.48, 0.84, 1.34, None, None, None, None, None, None),
    "Model 2 (plan only)": (None, None, None, None, None, 0.01, 0.23, 1.42, 0.37, 1.06, 3.85),
    "Model 3 (5 sweeps)": (93.6, 80.1, 0.46, 0.83, 1.35, 0.01, 0.15, 0.93, 0.36, 0.86, 3.09),
    "Model 4 (no gamma)": (94.2, 81.1, 0.45, 0.80, 1.30, 0.01, 0.29, 1.40, 0.36, 1.02, 3.26),
    "Model 5 (full)": (94.2, 81.1, 0.45, 0.80, 1.31, 0.01, 0.09, 0.78, 0.35, 0.77, 2.99),
}

PLANNING_COLUMNS = [f"L2 {t}s (m)" for t in ("1.0", "2.0", "3.0")] + \
    [f"Collision {t}s (%)" for t in ("0.5", "1.0", "1.5", "2.0", "2.5", "3.0")] + \
    [f"Lane violation {t}s (%)" for t in ("1.0", "2.0", "3.0")]
DETECTION_COLUMNS = [f"mAP@{t}" for t in ("0.5", "0.6", "0.7", "0.8", "0.9")]
FORECAST_COLUMNS = [f"{k} {t}s (m)" for k in ("L2 along", "L2 across", "L1", "L2")
                    for t in ("0", "1", "2", "3")]
ORIENTATION_COLUMNS = [c for lo, hi in zip(ORIENTATION_BINS[:-1], ORIENTATION_BINS[1:])
                       for c in (f"matched % {lo:g}-{hi:g} deg", f"median error {lo:g}-{hi:g} deg")]
AHEAD_COLUMNS = [c for lo, hi in zip(AHEAD_BANDS[:-1], AHEAD_BANDS[1:])
                 for c in (f"n {lo:g}-{hi:g} m", f"matched % {lo:g}-{hi:g} m")] + ["n elsewhere", "matched % elsewhere"]
ABLATION_COLUMNS = ["mAP@0.5", "mAP@0.7"] + [f"Prediction L2 {t}s (m)" for t in (1, 2, 3)] + \
    [f"Collision {t}s (%)" for t in (1, 2, 3)] + [f"Traffic violation {t}s (%)" for t in (1, 2, 3)]


@dataclass
class Table:
    """One table: ``rows`` are ``(method, paper name or None, values)``; values may be None."""

    title: str
    columns: list[str]
    paper: dict[str, tuple]
    digits: list[int]  # decimals per column
    rows: list[tuple[str, str | None, list[float | None]]] = field(default_factory=list)
    note: str = ""

    def add(self, method: str, paper_name: str | None, values: list[float | None]) -> None:
        if len(values) != len(self.columns):
            raise ValueError(f"values: {len(values)} for {len(self.columns)} columns")
        self.rows.append((method, paper_name, list(values)))

    def _all_rows(self) -> list[tuple[str, list, tuple]]:
        used = {p for _, p, _ in self.rows if p}
        out = [(m, v, self.paper.get(p, (None,) * len(self.columns)) if p else (None,) * len(self.columns))
               for m, p, v in self.rows]
        out += [(f"{name} (paper only)", [None] * len(self.columns), vals)
                for name, vals in self.paper.items() if name not in used]
        return out

    def markdown(self) -> str:
        cell = lambda v, d: EMPTY if v is None else f"{v:.{d}f}"  # noqa: E731
        pc = bool(self.paper)  # a table of our own (no paper numbers) has no paper columns
        head = ["Method"] + self.columns + ([f"paper: {c}" for c in self.columns] if pc else [])
        lines = [f"### {self.title}", "", "| " + " | ".join(head) + " |",
                 "|" + "---|" * len(head)]
        for m, ours, paper in self._all_rows():
            lines.append("| " + " | ".join([m] + [cell(v, d) for v, d in zip(ours, self.digits)]
                                           + ([cell(v, d) for v, d in zip(paper, self.digits)] if pc else []))
                         + " |")
        lines += ["", f"{EMPTY}: no data (empty split, no vehicles, or not applicable to the method)."]
        if self.note:
            lines += ["", self.note]
        return "\n".join(lines) + "\n"

    def csv(self) -> str:
        buf = io.StringIO()
        w = csv.writer(buf)
        pc = bool(self.paper)
        w.writerow(["method"] + self.columns + ([f"paper: {c}" for c in self.columns] if pc else []))
        for m, ours, paper in self._all_rows():
            w.writerow([m] + ["" if v is None else f"{v:.6g}" for v in list(ours) + (list(paper) if pc else [])])
        return buf.getvalue()


def planning_table() -> Table:
    return Table("Table 3: planning metrics", PLANNING_COLUMNS, PAPER_PLANNING,
                 [3] * 3 + [2] * 9)


def detection_table() -> Table:
    return Table("Table 4: detection mAP @ BEV IoU (vehicles with >= 1 LiDAR point)",
                 DETECTION_COLUMNS, PAPER_DETECTION, [1] * 5)


def forecast_table() -> Table:
    return Table("Table 1: motion forecasting (detections matched at IoU >= 0.5)", FORECAST_COLUMNS,
                 PAPER_FORECAST, [2] * 16)


def orientation_table() -> Table:
    return Table("Detection orientation (not in the paper): vehicles matched within 2 m, median "
                 "heading error [deg], by the vehicle's heading relative to the ego", ORIENTATION_COLUMNS,
                 {}, [1] * len(ORIENTATION_COLUMNS),
                 note="A detector that puts every box parallel (or square) to the ego shows here as a "
                      "median error that grows with the bin; mAP at IoU >= 0.5 hides it.")


def ahead_table() -> Table:
    return Table(f"Detection of the vehicles ahead (not in the paper): vehicles within {AHEAD_HALF_WIDTH:g} m "
                 "of the ego's axis, by distance ahead, and every other vehicle; the share matched within "
                 "2 m at the checkpoint's det_threshold", AHEAD_COLUMNS, {}, [0, 1] * (len(AHEAD_COLUMNS) // 2),
                 note="The vehicles a planner brakes for; the nmp planner's collision guard sees only the "
                      "detections above det_threshold (nmp_sumo.evaluation.detection).")


MANEUVER_COLUMNS = [f"{k} {c}" for k in ("left", "right", "straight") for c in ("n", "L2 3s", "off route %")]


def maneuver_table() -> Table:
    return Table("Junctions by manoeuvre (not in the paper): samples whose demonstration reaches a "
                 "junction within 3 s, by its turn; plan L2 at 3 s [m] and plans leaving the route [%]",
                 MANEUVER_COLUMNS, {}, [0, 2, 1] * 3,
                 note="Left / right: the demonstration turns by more than 20 deg over the horizon; "
                      "off route: a waypoint outside the route channel's lanes "
                      "(nmp_sumo.evaluation.maneuvers).")


def ablation_table() -> Table:
    return Table("Table 2: ablation (models 1-5)", ABLATION_COLUMNS, PAPER_ABLATION,
                 [1, 1] + [2] * 9)
