"""The bundled networks (``sumo_nets/``) and validation of user-given SUMO files.

The catalog ``sumo_nets/catalog.json`` lists each net with its demand, additional files, traffic
lights and named ego routes; a real-city net (``sumo_nets/real/``) also names the ``.sumocfg`` it
runs and the share of its demand (``scale``).  An installed wheel carries the folder as the data package
``nmp_sumo.sim.nets_data`` (pyproject.toml maps it); a source checkout (editable install) reads
the top-level ``sumo_nets/``; ``$NMP_SUMO_NETS`` overrides both.
"""

from __future__ import annotations

import gzip
import importlib.resources
import json
import os
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

from nmp_sumo.errors import UserError


NETS_PACKAGE = "nmp_sumo.sim.nets_data"  # what the wheel installs sumo_nets/ as


def _installed_nets() -> Path | None:
    """The nets installed with the package (a wheel or ``pip install .``), found through
    importlib.resources; ``None`` in a source checkout, where no such package exists."""
    try:
        root = importlib.resources.files(NETS_PACKAGE)
    except ModuleNotFoundError:
        return None
    cat = root.joinpath("catalog.json")  # a namespace package's root is no Path, its files are
    return Path(str(cat)).parent if isinstance(cat, Path) and cat.is_file() else None


def nets_root() -> Path:
    """Where the bundled ``sumo_nets/`` folder is: ``$NMP_SUMO_NETS`` if set, else the installed
    data package, else ``sumo_nets/`` beside the package in the source tree."""
    env = os.environ.get("NMP_SUMO_NETS")
    if env:
        return Path(env)
    return _installed_nets() or Path(__file__).resolve().parents[2] / "sumo_nets"


def nets_dir() -> Path:
    """The bundled ``sumo_nets/`` folder, checked to hold its catalog."""
    d = nets_root()
    if not (d / "catalog.json").is_file():
        raise UserError(f"{d}: no catalog.json of bundled nets (set NMP_SUMO_NETS to the sumo_nets folder)")
    return d


@dataclass(frozen=True)
class EgoRoute:
    name: str
    edges: tuple[str, ...]
    depart_time: float  # [s] after the warm-up
    purpose: str
    depart_lane: str = "best"
    depart_pos: str = "base"


@dataclass(frozen=True)
class BundledNet:
    name: str
    description: str
    net: Path
    routes: tuple[Path, ...]
    additional: tuple[Path, ...]
    tls: tuple[str, ...]
    ego_routes: dict[str, EgoRoute]
    # a real-city scenario folder runs its own ``.sumocfg`` (its window, demand, signal programs
    # and types); ``routes`` / ``additional`` then list the files it names
    sumocfg: Path | None = None
    scale: float = 1.0  # SUMO's --scale: the share of the demand inserted (1 = all of it)
    source: str = ""  # where the files come from and their licence (real-city nets)


def catalog() -> dict[str, BundledNet]:
    """Every bundled net by name."""
    d = nets_dir()
    raw = json.loads((d / "catalog.json").read_text())
    entries = raw["nets"] if isinstance(raw, dict) and "nets" in raw else raw
    if isinstance(entries, dict):
        entries = list(entries.values())
    out = {}
    for e in entries:
        routes = {}
        for rname, r in e.get("ego_routes", {}).items():
            routes[rname] = EgoRoute(rname, tuple(r["edges"]), float(r.get("depart_time", 0.0)),
                                     r.get("purpose", ""), str(r.get("depart_lane", "best")),
                                     str(r.get("depart_pos", "base")))
        out[e["name"]] = BundledNet(
            e["name"], e.get("description", ""), d / e["net"],
            tuple(d / p for p in e.get("routes", [])), tuple(d / p for p in e.get("additional", [])),
            tuple(e.get("tls", [])), routes,
            d / e["sumocfg"] if e.get("sumocfg") else None, float(e.get("scale", 1.0)),
            str(e.get("source", "")))
    return out


def get_net(name: str) -> BundledNet:
    cat = catalog()
    if name not in cat:
        raise UserError(f"net: unknown bundled net {name!r}, expected one of {', '.join(sorted(cat))}")
    return cat[name]


def _root_tag(path: Path) -> str:
    """The root element's tag, after parsing the whole file (a truncated file is an error)."""
    opener = gzip.open if path.suffix == ".gz" else open
    tag = None
    try:
        with opener(path, "rb") as f:
            for event, elem in ET.iterparse(f, events=("start", "end")):
                if tag is None:
                    tag = elem.tag
                if event == "end":
                    elem.clear()
        if tag is not None:
            return tag
    except (ET.ParseError, OSError, EOFError) as e:
        raise UserError(f"{path}: not well-formed XML ({' '.join(str(e).split())[:100]})") from None
    raise UserError(f"{path}: empty XML file")


def check_sumo_file(path: str | Path, kind: str) -> Path:
    """A user-given SUMO file exists and is the right kind of XML (``net``, ``routes``,
    ``additional`` or ``configuration``); otherwise a :class:`UserError` naming it."""
    p = Path(path)
    expected = {"net": ("net",), "routes": ("routes",), "additional": ("additional", "add", "routes"),
                "configuration": ("configuration", "sumoConfiguration")}[kind]
    if not p.is_file():
        raise UserError(f"{p}: no such file (expected a SUMO {kind} file)")
    tag = _root_tag(p)
    if tag not in expected:
        raise UserError(f"{p}: root element <{tag}>, expected <{expected[0]}> (a SUMO {kind} file)")
    return p.resolve()


def sumocfg_inputs(path: Path) -> tuple[Path | None, tuple[Path, ...], tuple[Path, ...]]:
    """The net, route and additional files a ``.sumocfg`` names (resolved, each checked)."""
    root = ET.parse(path).getroot()
    inp = root.find("input")
    if inp is None:
        raise UserError(f"{path}: no <input> section (expected net-file, route-files)")

    def files(tag: str) -> list[Path]:
        el = inp.find(tag)
        if el is None or not el.get("value"):
            return []
        return [(path.parent / v.strip()).resolve() for v in el.get("value").split(",") if v.strip()]

    nets = files("net-file")
    if not nets:
        raise UserError(f"{path}: <input> has no net-file value")
    net = check_sumo_file(nets[0], "net")
    routes = tuple(check_sumo_file(p, "routes") for p in files("route-files"))
    adds = tuple(check_sumo_file(p, "additional") for p in files("additional-files"))
    return net, routes, adds
