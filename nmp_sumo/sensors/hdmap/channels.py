"""The M map channels of the BEV raster (paper section 3.1), in one table.

Every channel is ``uint8``: binary channels hold 0 or 255; ``SPEED_LIMIT`` holds
``round(255 * min(speed_limit / speed_norm, 1))`` with ``speed_norm`` from
:class:`nmp_sumo.sensors.hdmap.raster.RasterConfig` (default 40 m/s), 0 off the road.
Static channels are rendered once per net; dynamic ones are drawn each frame.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Channel:
    """One map channel: its index in the ``(M, H, W)`` raster and what a lit pixel means."""

    index: int
    name: str
    static: bool  # rendered once per net (True) or drawn per frame from the live state (False)
    meaning: str


DRIVABLE, INTERSECTION, LANE_CENTRE, DASHED_BOUNDARY, SOLID_BOUNDARY, SOLID_YELLOW, STOP_LINE, \
    YIELD, TL_RED, TL_YELLOW, TL_GREEN, ROUTE, SPEED_LIMIT = range(13)

CHANNELS: tuple[Channel, ...] = (
    Channel(DRIVABLE, "drivable", True,
            "road a car may drive on: lanes allowing a motor vehicle (junction lanes included) "
            "and junction areas"),
    Channel(INTERSECTION, "intersection", True, "junction areas (SUMO junction shapes)"),
    Channel(LANE_CENTRE, "lane_centre", True, "centre lines of normal lanes, 1 px"),
    Channel(DASHED_BOUNDARY, "dashed_boundary", True,
            "boundary between two lanes of one edge where a car may change lanes, 1 px"),
    Channel(SOLID_BOUNDARY, "solid_boundary", True,
            "boundary where a lane change is not allowed, and the road edge, 1 px"),
    Channel(SOLID_YELLOW, "solid_yellow", True,
            "divider between opposite directions of a road (the lane-violation line), 1 px"),
    Channel(STOP_LINE, "stop_line", True,
            "end of each lane entering an intersection, across the lane, 1 px"),
    Channel(YIELD, "yield", True,
            "last metres of lanes that must yield at an unsignalised junction "
            "(link state m, s, w or =)"),
    Channel(TL_RED, "tl_red", False,
            "last metres of lanes whose traffic-light link is red (r) or red-yellow (u)"),
    Channel(TL_YELLOW, "tl_yellow", False, "last metres of lanes whose link is yellow (y)"),
    Channel(TL_GREEN, "tl_green", False,
            "last metres of lanes whose link is green (G protected, g permissive, s right-on-red)"),
    Channel(ROUTE, "route", False,
            "lanes of the ego's route ahead from which it goes on (not a turn bay that leaves it), "
            "through the junction lanes that connect them"),
    Channel(SPEED_LIMIT, "speed_limit", True,
            "lane speed limit, 0..255 = 0..speed_norm [m/s] (not binary)"),
)
NUM_CHANNELS = len(CHANNELS)
# What the ``route`` channel draws, as a dataset's manifest records it (``route_lanes``):
# "going_on", the lanes from which the route goes on (queries.route_lane_indices); a manifest
# without the key was made when the channel drew "every" lane of the route's edges
ROUTE_LANES = "going_on"
ROUTE_LANES_BEFORE = "every"
STATIC_BINARY = tuple(c.index for c in CHANNELS if c.static and c.index != SPEED_LIMIT)

# SUMO traffic-light state char -> channel (o / O = off: no channel)
SIGNAL_CHANNEL = {"r": TL_RED, "u": TL_RED, "y": TL_YELLOW, "G": TL_GREEN, "g": TL_GREEN,
                  "s": TL_GREEN}


def channel_table_markdown() -> str:
    """The channel table as Markdown (for the README)."""
    rows = ["| index | name | static | meaning |", "|---|---|---|---|"]
    rows += [f"| {c.index} | `{c.name}` | {'yes' if c.static else 'per frame'} | {c.meaning} |"
             for c in CHANNELS]
    return "\n".join(rows)
