"""Staging situations with SUMO's own vehicles: insert one, force its speed or its speed mode, make
it change lane or keep its lane, stop, park or remove it, read where it is on its lane; and the
vehicle types those insertions resolve to.

Each function takes the libsumo handle of a running :class:`~nmp_sumo.sim.session.Session`
and turns a refusal of SUMO into a :class:`~nmp_sumo.sim.failure.SimulationError` naming the
vehicle.
"""

from __future__ import annotations

from types import ModuleType

from nmp_sumo.sim.failure import SimulationError, one_line

# The bundled vehicle types (sumo_nets/vtypes.add.xml) carry this prefix so that they never
# clash with a user's own types (``bus``, ``passenger``, ``DEFAULT_VEHTYPE``): SUMO refuses to
# start when two files define the same id, and a user's type is never redefined.
BUNDLED_VTYPE_PREFIX = "nmp_"
EGO_VTYPE = "nmp_ego"  # the ego car
MIX_VTYPE = "nmp_mix"  # the random-demand mix (a vTypeDistribution)


def resolve_vtype(sumo: ModuleType, vtype: str) -> str:
    """The loaded type for ``vtype``: itself when a loaded file defines it (a user's type
    wins), else the bundled ``nmp_`` type of that name, else ``DEFAULT_VEHTYPE``."""
    types = set(sumo.vehicletype.getIDList())
    for name in (vtype, BUNDLED_VTYPE_PREFIX + vtype):
        if name in types:
            return name
    return "DEFAULT_VEHTYPE"


def add_vehicle(sumo: ModuleType, vid: str, route_edges: list[str], vtype: str,
                depart_lane: str = "best", depart_pos: str = "base", depart_speed: str = "0") -> None:
    """Insert a plain SUMO vehicle of the loaded type ``vtype`` now, on a route of its own
    (``{vid}_route``)."""
    try:
        sumo.route.add(f"{vid}_route", list(route_edges))
        sumo.vehicle.add(vid, f"{vid}_route", typeID=vtype, depart="now", departLane=depart_lane,
                         departPos=depart_pos, departSpeed=depart_speed)
    except Exception as e:
        raise SimulationError(f"cannot insert {vid}: {one_line(e)}") from None


def set_speed(sumo: ModuleType, vid: str, speed: float, duration: float = 0.0) -> None:
    """Force a SUMO vehicle's speed [m/s] (``-1`` gives it back to its driver model);
    with ``duration`` > 0 it reaches the speed smoothly over that time [s]."""
    try:
        if duration > 0:
            sumo.vehicle.slowDown(vid, speed, duration)
        else:
            sumo.vehicle.setSpeed(vid, speed)
    except Exception as e:
        raise SimulationError(f"cannot set the speed of {vid}: {one_line(e)}") from None


def change_lane(sumo: ModuleType, vid: str, lane_index: int, duration: float = 3.0) -> None:
    """Ask a SUMO vehicle to change to ``lane_index`` within ``duration`` [s] (a staged cut-in)
    and hold it there."""
    try:
        sumo.vehicle.setLaneChangeMode(vid, 0)
        sumo.vehicle.changeLane(vid, lane_index, duration)
    except Exception as e:
        raise SimulationError(f"cannot change the lane of {vid}: {one_line(e)}") from None


def keep_lane(sumo: ModuleType, vid: str) -> None:
    """Forbid a SUMO vehicle's own lane changes (staged following situations)."""
    try:
        sumo.vehicle.setLaneChangeMode(vid, 0)
    except Exception as e:
        raise SimulationError(f"cannot fix the lane of {vid}: {one_line(e)}") from None


def set_speed_mode(sumo: ModuleType, vid: str, mode: int) -> None:
    """Set a SUMO vehicle's speed mode bits (``vehicle.setSpeedMode``; 31 is SUMO's default)."""
    try:
        sumo.vehicle.setSpeedMode(vid, int(mode))
    except Exception as e:
        raise SimulationError(f"cannot set the speed mode of {vid}: {one_line(e)}") from None


def stop(sumo: ModuleType, vid: str, edge: str, pos: float, lane_index: int, duration: float,
         parking: bool = False) -> None:
    """Stop a SUMO vehicle on ``edge``'s lane ``lane_index`` at ``pos`` [m] for ``duration`` [s];
    ``parking``: it parks beside the road (off the lane; SUMO places it one lane width to the
    right of the edge's outer lane) and no longer blocks the lane."""
    try:
        sumo.vehicle.setStop(vid, edge, float(pos), int(lane_index), float(duration),
                             sumo.STOP_PARKING if parking else sumo.STOP_DEFAULT)
    except Exception as e:
        raise SimulationError(f"cannot stop {vid}: {one_line(e)}") from None


def is_stopped(sumo: ModuleType, vid: str) -> bool:
    """A SUMO vehicle stands at a stop of its own (a ``<stop>`` or ``setStop``: a parked or broken-
    down car, a bus at its stop), not in traffic; False for a vehicle SUMO no longer has."""
    try:
        return bool(sumo.vehicle.getStopState(vid) & 1)
    except Exception:
        return False


def odometer(sumo: ModuleType, vid: str) -> float | None:
    """[m] the distance a SUMO vehicle has driven since its insertion (``vehicle.getDistance``);
    None for a vehicle SUMO no longer has."""
    try:
        return float(sumo.vehicle.getDistance(vid))
    except Exception:
        return None


def lane_position(sumo: ModuleType, vid: str) -> float:
    """[m] a SUMO vehicle's front bumper along its current lane."""
    try:
        return float(sumo.vehicle.getLanePosition(vid))
    except Exception as e:
        raise SimulationError(f"cannot read the lane position of {vid}: {one_line(e)}") from None


def remove(sumo: ModuleType, vid: str) -> None:
    """Take a SUMO vehicle out of the simulation now (and out of the read-out: libsumo fails the
    next step for a removed vehicle that is still subscribed)."""
    try:
        sumo.vehicle.unsubscribe(vid)
        sumo.vehicle.remove(vid)
    except Exception as e:
        raise SimulationError(f"cannot remove {vid}: {one_line(e)}") from None
