"""The scenario's own time window and the traffic warm-up inside it.

Real scenarios rarely start at t = 0: a ``.sumocfg``'s ``<begin>`` / ``<end>`` is its demand
window (often 25200-28800 s), and a routes file's vehicles may first depart an hour in.  A
simulation runs from the window's begin (SUMO's ``--begin``); the ego departs after a warm-up
that lets the net fill (:class:`WarmupConfig`), and the episode ends before the window's end.

- ``--sumocfg``: the window is the configuration's ``<begin>`` (default 0) to its ``<end>``
  (default: the demand's last departure); a begin >= end, or no vehicle departing inside the
  window, is a :class:`~nmp_sumo.errors.UserError` naming the file.
- ``--net --routes``: from the demand's first departure to its last (open-ended when every
  vehicle departs at the same instant).

The demand is read from the vehicles, trips and flows of the route (and additional) files, gzip
included.  Pure file parsing: no SUMO here.
"""

from __future__ import annotations

import gzip
import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

from nmp_sumo.errors import UserError

FLOW_DEFAULT_SPAN = 86400.0  # [s] SUMO's default for a flow without end or number: 24 h


@dataclass(frozen=True)
class TimeWindow:
    """The simulated time window of a scenario: SUMO starts at ``begin`` [s]; the episode must
    end by ``end`` [s] (``math.inf``: no end)."""

    begin: float = 0.0  # [s]
    end: float = math.inf  # [s]

    def __post_init__(self) -> None:
        if not math.isfinite(self.begin) or self.begin < 0:
            raise ValueError(f"begin: must be a finite time >= 0 [s], got {self.begin}")
        if not self.end > self.begin:
            raise ValueError(f"end: must be > begin ({self.begin} s), got {self.end}")

    def describe(self) -> dict:
        return {"begin": self.begin, "end": self.end if math.isfinite(self.end) else None}


@dataclass(frozen=True)
class WarmupConfig:
    """When the ego departs on a user's scenario: once the net has filled.

    SUMO's running-vehicle count is averaged over consecutive windows of ``window`` [s]; the net
    has filled when a window's mean exceeds the previous window's by less than ``min_growth`` (a
    fraction) and is above zero.  The warm-up is capped at ``max_warmup`` [s] after the window's
    begin, and ends early when the demand is exhausted.

    Measured with SUMO 1.28 (step 0.1 s, seed 0, each ``.sumocfg`` run from its begin, the count
    sampled every 1 s): the three real-city nets fill for minutes, and this rule stops at
    284 s on bologna_acosta (460 vehicles, 89 % of the most seen in 400 s, 516), at 277 s on
    hamburg_tavf (1030 of 1173, 88 %) and at 278 s on bangalore_krcircle (33 of 42, 79 %); a
    ``min_growth`` of 0.05 over 30 s windows is where the rise has flattened, and the 300 s cap
    bounds the cost (hamburg_tavf steps at about 1 s of wall time per simulated second).
    """

    window: float = 30.0  # [s]
    min_growth: float = 0.05  # [-] relative rise of the mean count between windows
    max_warmup: float = 300.0  # [s]

    def __post_init__(self) -> None:
        if not self.window > 0:
            raise ValueError(f"window: must be > 0 [s], got {self.window}")
        if self.min_growth < 0:
            raise ValueError(f"min_growth: must be >= 0, got {self.min_growth}")
        if self.max_warmup < 0:
            raise ValueError(f"max_warmup: must be >= 0 [s], got {self.max_warmup}")


def has_filled(counts: list[float], steps_per_window: int, min_growth: float) -> bool:
    """Whether the running-vehicle ``counts`` (one per step, oldest first) have stopped rising:
    the mean of the last ``steps_per_window`` exceeds the mean of the window before by less than
    ``min_growth`` (relative) and is above zero."""
    n = int(steps_per_window)
    if n < 1 or len(counts) < 2 * n:
        return False
    last = sum(counts[-n:]) / n
    prev = sum(counts[-2 * n:-n]) / n
    return last > 0 and last < prev * (1.0 + min_growth) + 1e-9


def parse_time(value: str | None) -> float | None:
    """A SUMO time value [s]: seconds (``"3600"``, ``"3600.5"``) or ``[[d:]h:]m:s``; ``None``
    for anything else (``"triggered"``, ``"now"``, missing)."""
    if value is None:
        return None
    v = value.strip()
    try:
        parts = [float(p) for p in v.split(":")]
    except ValueError:
        return None
    if not parts or len(parts) > 4 or not all(math.isfinite(p) for p in parts):
        return None
    scale = (1.0, 60.0, 3600.0, 86400.0)
    return float(sum(p * scale[i] for i, p in enumerate(reversed(parts))))


@dataclass(frozen=True)
class Demand:
    """The departures a set of demand files holds: ``intervals`` [(first, last)] [s], one per
    vehicle or trip (first == last) and one per flow."""

    intervals: tuple[tuple[float, float], ...]

    @property
    def first(self) -> float:
        return min(a for a, _ in self.intervals)

    @property
    def last(self) -> float:
        return max(b for _, b in self.intervals)

    def departs_within(self, begin: float, end: float) -> bool:
        """Whether any vehicle departs in ``[begin, end)`` [s]."""
        return any(a < end and b >= begin for a, b in self.intervals)


def _flow_interval(el: ET.Element) -> tuple[float, float]:
    begin = parse_time(el.get("begin"))
    begin = 0.0 if begin is None else begin
    end = parse_time(el.get("end"))
    if end is None:
        number = el.get("number")
        period = parse_time(el.get("period"))
        if number is not None and period is not None:
            end = begin + float(number) * period
        else:
            end = begin + FLOW_DEFAULT_SPAN
    return begin, max(begin, end)


def read_demand(files: tuple[Path, ...] | list[Path]) -> Demand:
    """Every departure of the ``<vehicle>``, ``<trip>`` and ``<flow>`` elements of ``files``
    (plain or gzip XML); non-numeric departures (``triggered``) are left out."""
    out: list[tuple[float, float]] = []
    for path in files:
        opener = gzip.open if Path(path).suffix == ".gz" else open
        try:
            with opener(path, "rb") as f:
                depth = 0
                for event, el in ET.iterparse(f, events=("start", "end")):
                    if event == "start":
                        depth += 1
                        continue
                    depth -= 1
                    if depth == 1:  # a child of the root: the demand's own elements
                        if el.tag in ("vehicle", "trip"):
                            t = parse_time(el.get("depart"))
                            if t is not None:
                                out.append((t, t))
                        elif el.tag == "flow":
                            out.append(_flow_interval(el))
                        el.clear()
        except (ET.ParseError, OSError, EOFError) as e:
            raise UserError(f"{path}: not well-formed XML ({' '.join(str(e).split())[:100]})") from None
    return Demand(tuple(out))


def routes_window(route_files: tuple[Path, ...]) -> TimeWindow:
    """``--net --routes``: from the demand's first departure to its last."""
    demand = read_demand(route_files)
    names = ", ".join(str(p) for p in route_files)
    if not demand.intervals:
        raise UserError(f"{names}: no vehicle, trip or flow departs (the demand is empty)")
    begin, last = max(0.0, demand.first), demand.last
    return TimeWindow(begin, last if last > begin else math.inf)


def sumocfg_window(cfg: Path, demand_files: tuple[Path, ...]) -> TimeWindow:
    """``--sumocfg``: the configuration's ``<time>`` begin/end, checked against its demand."""
    root = ET.parse(cfg).getroot()

    def value(tag: str) -> float | None:
        el = root.find(f"time/{tag}")
        if el is None:
            el = root.find(f".//{tag}")
        if el is None or el.get("value") is None:
            return None
        t = parse_time(el.get("value"))
        if t is None:
            raise UserError(f"{cfg}: <{tag}> value {el.get('value')!r} is not a time [s]")
        return t

    begin = value("begin")
    begin = 0.0 if begin is None else begin
    end = value("end")
    if end is not None and end < 0:  # SUMO's -1: run until the demand is over
        end = None
    if begin < 0:
        raise UserError(f"{cfg}: <begin> {begin:g} s is negative")
    if end is not None and not begin < end:
        raise UserError(f"{cfg}: <begin> {begin:g} s is not before <end> {end:g} s")
    demand = read_demand(demand_files)
    stop = math.inf if end is None else end
    if not demand.departs_within(begin, stop):
        span = f"[{begin:g}, {end:g}) s" if end is not None else f"from {begin:g} s on"
        first = f"; its demand departs {demand.first:g}-{demand.last:g} s" if demand.intervals else \
            "; its route files hold no vehicle, trip or flow"
        raise UserError(f"{cfg}: no vehicle departs in its window {span}{first}")
    if end is None:
        end = demand.last if demand.last > begin else math.inf
    return TimeWindow(begin, end)
