"""The simulation session on real libsumo (headless), on a straight 500 m test road."""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import numpy as np
import pytest

from nmp_sumo.sim.session import Session, SumoInputs
from nmp_sumo.sim.tracker import Trajectory

ROOT = Path(__file__).resolve().parent.parent
LANE0_Y = -4.8  # centre of lane E_0 (netconvert: two 3.2 m lanes right of the centre line)
LANE1_Y = -1.6


@pytest.fixture
def session(straight_net, straight_types):
    with Session(SumoInputs(net=straight_net, routes=(straight_types,)), seed=1) as s:
        yield s


def _straight(t0: float, x0: float, y: float, speed: float, duration: float = 10.0) -> Trajectory:
    t = t0 + np.arange(0.0, duration + 1e-9, 0.5)
    return Trajectory(t, np.stack([x0 + speed * (t - t0), np.full_like(t, y)], axis=1))


def test_box_centre_and_heading_on_a_straight_east_west_road(session):
    session.add_vehicle("east", ["E"], vtype="car", depart_lane="0", depart_pos="50", depart_speed="10")
    session.add_vehicle("west", ["W"], vtype="car", depart_lane="0", depart_pos="50", depart_speed="10")
    st = session.step()
    session.set_actor_speed("east", 10.0)
    session.set_actor_speed("west", 10.0)
    i, j = list(st.actors.ids).index("east"), list(st.actors.ids).index("west")
    # front bumper at 50 m along the lane -> the box centre is 4.5 / 2 m behind it
    assert st.actors.x[i] == pytest.approx(50.0 - 2.25)
    assert st.actors.y[i] == pytest.approx(LANE0_Y)
    assert st.actors.heading[i] == pytest.approx(0.0)  # east
    assert st.actors.x[j] == pytest.approx(500.0 - 50.0 + 2.25)
    assert abs(st.actors.heading[j]) == pytest.approx(np.pi)  # west
    assert st.actors.length[i] == 4.5 and st.actors.width[i] == 1.8 and st.actors.height[i] == 1.5
    for _ in range(20):
        st = session.step()
    # physics sanity: 10 m/s for 2 s moves 20 m
    assert st.actors.x[i] == pytest.approx(47.75 + 20.0, abs=0.05)
    assert st.actors.x[j] == pytest.approx(452.25 - 20.0, abs=0.05)
    assert st.actors.yaw_rate[i] == pytest.approx(0.0)
    assert st.actors.lane[i] == "E_0"


def test_external_ego_tracks_a_straight_trajectory_then_stops_and_the_follower_brakes(session):
    session.add_vehicle("follower", ["E"], vtype="car", depart_lane="0", depart_pos="5", depart_speed="10")
    session.step()
    session.keep_lane("follower")  # it must follow, not overtake
    session.add_ego(["E"], mode="external", vtype="ego", depart_lane="0", depart_pos="30", depart_speed="10")
    st = session.step()
    assert st.ego is not None and st.ego.mode == "external"
    x0, t0 = st.ego.x, st.time
    session.command_ego(_straight(t0, x0, LANE0_Y, 10.0))
    errs = []
    for _ in range(50):  # 5 s
        st = session.step()
        ref = np.array([x0 + 10.0 * (st.time - t0), LANE0_Y])
        errs.append(np.hypot(st.ego.x - ref[0], st.ego.y - ref[1]))
    assert max(errs) < 0.1
    assert st.ego.speed == pytest.approx(10.0, abs=0.05)
    # SUMO sees the ego where we put it (front bumper = centre + length / 2)
    k = st.ego_index
    assert st.actors.x[k] == pytest.approx(st.ego.x)
    fol = list(st.actors.ids).index("follower")
    v_follow_before = st.actors.speed[fol]
    session.command_ego(None)  # brake to a stop
    speeds, follow = [], []
    for _ in range(60):
        st = session.step()
        speeds.append(st.ego.speed)
        follow.append(st.actors.speed[list(st.actors.ids).index("follower")])
    assert speeds[-1] == 0.0 and min(speeds) >= 0.0  # stopped, never reversed
    assert np.all(np.diff(speeds) <= 1e-9)
    assert min(follow) < v_follow_before - 3.0  # the SUMO follower braked behind the ego
    assert not session.collision_events


def test_staged_crash_is_detected_and_a_near_miss_is_not(straight_net, straight_types):
    for lane_y, depart_lane, crash in ((LANE0_Y, "0", True), (LANE1_Y, "1", False)):
        with Session(SumoInputs(net=straight_net, routes=(straight_types,)), seed=1) as s:
            s.add_vehicle("parked", ["E"], vtype="car", depart_lane="0", depart_pos="120", depart_speed="0")
            s.step()
            s.set_actor_speed("parked", 0.0)
            s.add_ego(["E"], mode="external", depart_lane=depart_lane, depart_pos="30", depart_speed="10")
            st = s.step()
            t_start = st.time
            s.command_ego(_straight(st.time, st.ego.x, lane_y, 10.0, duration=20.0))
            for _ in range(150):
                st = s.step()
            ego_events = [c for c in s.collision_events if "ego" in (c.id_a, c.id_b)]
            if crash:
                assert len(ego_events) == 1
                c = ego_events[0]
                assert {c.id_a, c.id_b} == {"ego", "parked"}
                # ego front (30 m at t_start, 10 m/s) meets the parked car's rear (120 - 4.5 m)
                assert c.time == pytest.approx(t_start + (115.5 - 30.0) / 10.0, abs=0.1 + 1e-9)
            else:
                assert ego_events == []  # passes 3.2 m to the side (1.4 m gap)


def test_ego_stopping_short_of_a_stopped_car_is_a_near_miss(session):
    session.add_vehicle("parked", ["E"], vtype="car", depart_lane="0", depart_pos="120", depart_speed="0")
    session.step()
    session.set_actor_speed("parked", 0.0)
    session.add_ego(["E"], mode="external", depart_lane="0", depart_pos="60", depart_speed="0")
    st = session.step()
    # creep up to 0.5 m behind it: rear of parked at 115.5 -> ego centre at 115.5 - 0.5 - 2.25
    target = 115.5 - 0.5 - 2.25
    t = st.time + np.array([0.0, 12.0, 100.0])
    session.command_ego(Trajectory(t, np.array([[st.ego.x, LANE0_Y], [target, LANE0_Y], [target, LANE0_Y]])))
    for _ in range(200):
        st = session.step()
    assert st.ego.speed < 0.05
    assert st.ego.x == pytest.approx(target, abs=0.3)
    assert not session.collision_events


def test_stop_at_reference_does_not_hang_the_tracker():
    """Regression: a Trajectory.stop_at hold (t0 + 1e6 s) made the look-ahead walk 1e7 time steps."""
    import time as _time

    from nmp_sumo.sim.tracker import BicycleTracker, TrackerConfig

    tr = BicycleTracker(TrackerConfig(), 0.0, 0.0, 0.0, 5.0)
    tr.command(Trajectory.stop_at(np.array([6.0, 0.0]), 0.0))
    t0 = _time.perf_counter()
    for k in range(60):
        s = tr.step(k * 0.1, 0.1)
    assert _time.perf_counter() - t0 < 1.0
    assert s.speed == 0.0 and s.x < 6.5


def _two_cars(gap: float):
    """Two 4.5 m x 1.8 m cars heading east on one line, ``gap`` [m] between bumpers (< 0: overlap)."""
    from nmp_sumo.sim.state import Actors

    def f(*v: float) -> np.ndarray:
        return np.array(v, dtype=np.float64)

    ids = np.array(["b", "a"], dtype=object)
    return Actors(ids, ids.copy(), ids.copy(), f(0.0, 4.5 + gap), f(0.0, 0.0), f(0.0, 0.0),
                  f(4.5, 4.5), f(1.8, 1.8), f(1.5, 1.5), f(0.0, 0.0), f(0.0, 0.0), f(0.0, 0.0),
                  np.array(["E_0", "E_0"], dtype=object))


def test_a_collision_is_one_event_from_the_first_step_of_its_overlap():
    from nmp_sumo.sim.readout import CollisionEvents
    from nmp_sumo.sim.state import Collision

    ev = CollisionEvents(margin=0.0)
    assert ev.update(_two_cars(0.5), 1.0) == ()  # 0.5 m apart
    assert ev.update(_two_cars(-0.3), 1.1) == (Collision(1.1, "a", "b"),)  # ids sorted in the pair
    assert ev.update(_two_cars(-0.4), 1.2) == (Collision(1.2, "a", "b"),)  # still the same event
    assert ev.events == [Collision(1.1, "a", "b")]
    assert ev.update(_two_cars(0.2), 1.3) == ()
    ev.update(_two_cars(-0.1), 1.4)  # a second overlap is a second event
    assert ev.events == [Collision(1.1, "a", "b"), Collision(1.4, "a", "b")]
    # boxes must overlap by more than the margin to count
    assert CollisionEvents(margin=0.5).update(_two_cars(-0.3), 1.0) == ()


def test_only_the_session_module_imports_libsumo():
    """The helpers (routing, signals, ego, staging, read-out) work through the session's handle."""
    import ast
    from pathlib import Path

    pkg = Path(__file__).resolve().parents[1] / "nmp_sumo"
    found = []
    for path in sorted(pkg.rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text())):
            names = [a.name for a in node.names] if isinstance(node, ast.Import) else \
                [node.module or ""] if isinstance(node, ast.ImportFrom) else []
            if any(n.split(".")[0] == "libsumo" for n in names):
                found.append(path.relative_to(pkg).as_posix())
    assert found == ["sim/session.py"]


@contextmanager
def _creeping_to_the_end_of_b3b2_bay_2() -> Iterator[Session]:
    """A session on grid_town whose external ego creeps at 0.25 m/s along the left-turn bay
    B3B2.bay_2, 0.38 m left of its centre line, towards its end (y 335.9) and on."""
    with Session(SumoInputs(net=ROOT / "sumo_nets" / "grid_town" / "grid_town.net.xml"), seed=1) as s:
        s.add_ego(["B3B2.bay", "B2C2"], mode="external", depart_lane="2", depart_pos="30", depart_speed="0")
        st = s.step()
        t = st.time + np.arange(0.0, 60.0, 0.5)
        s.command_ego(Trajectory(t, np.stack([np.full_like(t, 177.97), st.ego.y - 0.25 * (t - st.time)], axis=1)))
        yield s


def test_an_external_ego_at_its_lanes_end_stays_on_the_network():
    """SUMO's moveToXY puts a bumper 0.38 m left of a lane's centre line, a few centimetres from
    the lane's end, onto no lane for a step; the ego is still on its lane there and goes on onto
    the junction lane (grid_town's left-turn bay B3B2.bay_2 into :B2_3_0)."""
    import libsumo

    from nmp_sumo.sim.ego import LANE_END_GAP

    with _creeping_to_the_end_of_b3b2_bay_2() as s:
        unmapped, lanes = 0, []
        for _ in range(400):
            st = s.step()
            raw = libsumo.vehicle.getLaneID("ego")
            lanes.append(st.ego.lane)
            if raw == "":
                unmapped += 1
                assert st.ego.lane == "B3B2.bay_2"
                assert abs(st.ego.y - 2.25 - 335.9) <= LANE_END_GAP  # the bumper at the lane's end
            assert not st.ego.off_network
            if st.ego.lane.startswith(":"):
                break
        assert unmapped >= 1  # SUMO's dead band was crossed (the test means something)
        assert lanes[-1] == ":B2_3_0"


def test_an_external_ego_that_stops_at_its_lanes_end_stays_on_the_network():
    """A car that stops where SUMO lost it at its lane's end (the stop line) is kept on its route
    by SUMO from then on: it stands there for 10 s and never leaves the network."""
    import libsumo

    with _creeping_to_the_end_of_b3b2_bay_2() as s:
        held, lanes = None, set()
        for k in range(600):
            st = s.step()
            assert not st.ego.off_network
            if held is None and libsumo.vehicle.getLaneID("ego") == "":
                held = k  # stop right here
                t = st.time + np.arange(0.0, 30.0, 0.5)
                s.command_ego(Trajectory(t, np.stack([np.full_like(t, st.ego.x), np.full_like(t, st.ego.y)], axis=1)))
            elif held is not None:
                lanes.add(libsumo.vehicle.getLaneID("ego"))
                if k >= held + 100:
                    break
        assert held is not None and k == held + 100
        assert st.ego.speed < 0.05 and lanes <= {"B3B2.bay_2", ":B2_3_0"}
