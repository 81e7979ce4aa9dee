"""The ego's low-level controller: a kinematic bicycle model that tracks a commanded trajectory.

Pure (no SUMO): the simulation session calls :meth:`BicycleTracker.step` each simulation step and
pushes the resulting pose into SUMO.  The model is referenced at the ego's *box centre* (the
project's ego-frame origin), with path curvature ``kappa = tan(steer) / wheelbase``.

Tracking: longitudinal = feed-forward acceleration of the reference + PD on along-track position
and speed error; lateral = pure pursuit on a point of the reference ``lookahead`` ahead in time,
with a cross-track correction.  Every limit is enforced after the controller: speed >= 0 (never
reverses), acceleration, jerk, curvature (from the steering limit) and steering rate.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class TrackerConfig:
    """Limits and gains of the ego's bicycle-model tracker."""

    wheelbase: float = 2.8  # [m]
    max_steer: float = 0.6  # [rad] front-wheel angle limit (curvature limit tan(0.6)/2.8 = 0.245 1/m)
    max_steer_rate: float = 0.8  # [rad/s]
    max_accel: float = 3.0  # [m/s^2]
    max_decel: float = 8.0  # [m/s^2] (emergency braking)
    max_jerk: float = 15.0  # [m/s^3]
    max_speed: float = 30.0  # [m/s]
    k_pos: float = 1.0  # [1/s^2] along-track position gain
    k_vel: float = 2.0  # [1/s] speed gain
    lookahead_time: float = 0.8  # [s] pure-pursuit look-ahead along the reference
    min_lookahead: float = 3.0  # [m]

    def __post_init__(self) -> None:
        for name in ("wheelbase", "max_steer", "max_steer_rate", "max_accel", "max_decel",
                     "max_jerk", "max_speed", "lookahead_time", "min_lookahead"):
            if not getattr(self, name) > 0:
                raise ValueError(f"{name}: must be > 0, got {getattr(self, name)}")

    @property
    def max_curvature(self) -> float:
        """[1/m]"""
        return float(np.tan(self.max_steer) / self.wheelbase)


@dataclass(frozen=True)
class Trajectory:
    """A commanded trajectory in the world frame: positions at increasing times.

    ``t`` (K,) [s] absolute simulation times; ``xy`` (K, 2) [m] box-centre positions.
    Speeds are implied by the positions (finite differences). K >= 2.
    """

    t: np.ndarray
    xy: np.ndarray

    def __post_init__(self) -> None:
        t = np.asarray(self.t, dtype=np.float64)
        xy = np.asarray(self.xy, dtype=np.float64)
        if t.ndim != 1 or len(t) < 2 or xy.shape != (len(t), 2):
            raise ValueError(f"trajectory: need t (K,) and xy (K, 2) with K >= 2, got "
                             f"{t.shape} and {xy.shape}")
        if not (np.all(np.isfinite(t)) and np.all(np.isfinite(xy))):
            raise ValueError("trajectory: contains NaN or Inf")
        if np.any(np.diff(t) <= 0):
            raise ValueError("trajectory: times must increase strictly")
        object.__setattr__(self, "t", t)
        object.__setattr__(self, "xy", xy)

    def position(self, time: float) -> np.ndarray:
        """Reference position [m] at ``time`` (held at the ends)."""
        return np.array([np.interp(time, self.t, self.xy[:, 0]), np.interp(time, self.t, self.xy[:, 1])])

    def velocity(self, time: float) -> np.ndarray:
        """Reference velocity [m/s] at ``time`` (piecewise constant between samples, 0 past the end)."""
        if time >= self.t[-1]:
            return np.zeros(2)
        k = int(np.clip(np.searchsorted(self.t, time, side="right") - 1, 0, len(self.t) - 2))
        return (self.xy[k + 1] - self.xy[k]) / (self.t[k + 1] - self.t[k])

    def acceleration(self, time: float) -> float:
        """Reference longitudinal acceleration [m/s^2] from speed differences."""
        h = 0.25
        v1 = np.linalg.norm(self.velocity(time + h))
        v0 = np.linalg.norm(self.velocity(max(time - h, self.t[0])))
        return float((v1 - v0) / (h + min(h, time - self.t[0]) + 1e-9))

    def stop_point(self, eps: float = 0.05) -> np.ndarray | None:
        """Where the reference comes to rest: the first sample after which it moves less than
        ``eps`` [m] per segment; ``None`` when it is still moving at its last sample (a plan that
        is replaced before its end must not make the ego brake for its end point)."""
        step = np.linalg.norm(np.diff(self.xy, axis=0), axis=1)
        moving = np.flatnonzero(step > eps)
        if len(moving) == 0:
            return self.xy[0]
        last = int(moving[-1]) + 1
        return None if last == len(self.t) - 1 else self.xy[last]

    @staticmethod
    def stop_at(xy: np.ndarray, t0: float) -> "Trajectory":
        """A trajectory that stays at ``xy`` from ``t0`` on: the ego brakes to a stop there."""
        xy = np.asarray(xy, dtype=np.float64)
        return Trajectory(np.array([t0, t0 + 1e6]), np.stack([xy, xy]))


@dataclass
class BicycleState:
    """The tracker's state (mutable, owned by the tracker)."""

    x: float  # [m] box centre
    y: float  # [m]
    heading: float  # [rad]
    speed: float  # [m/s]
    accel: float = 0.0  # [m/s^2]
    steer: float = 0.0  # [rad] front-wheel angle


class BicycleTracker:
    """Tracks a :class:`Trajectory` with a kinematic bicycle model under limits."""

    def __init__(self, cfg: TrackerConfig, x: float, y: float, heading: float, speed: float,
                 curvature: float = 0.0) -> None:
        self.cfg = cfg
        steer = float(np.arctan(np.clip(curvature, -cfg.max_curvature, cfg.max_curvature) * cfg.wheelbase))
        self.state = BicycleState(float(x), float(y), float(heading), max(0.0, float(speed)), 0.0, steer)
        self.reference: Trajectory | None = None
        self.yaw_rate = 0.0

    @property
    def curvature(self) -> float:
        """Current path curvature [1/m]."""
        return float(np.tan(self.state.steer) / self.cfg.wheelbase)

    def command(self, trajectory: Trajectory | None) -> None:
        """Replace the reference (``None``: brake to a stop where it is)."""
        self.reference = trajectory

    def _controls(self, time: float) -> tuple[float, float]:
        """Desired (acceleration [m/s^2], curvature [1/m]) before limits."""
        cfg, s = self.cfg, self.state
        if self.reference is None:
            return -cfg.max_decel * 0.5, self.curvature
        ref = self.reference
        p = np.array([s.x, s.y])
        fwd = np.array([np.cos(s.heading), np.sin(s.heading)])
        p_ref = ref.position(time)
        v_ref_vec = ref.velocity(time)
        v_ref = float(np.linalg.norm(v_ref_vec))
        along = float(np.dot(p_ref - p, fwd))
        accel = ref.acceleration(time) + cfg.k_pos * along + cfg.k_vel * (v_ref - s.speed)
        if v_ref < 0.05 and abs(along) < 0.1 and s.speed < 0.3:
            accel = -cfg.max_decel  # arrived where the reference rests: hold, no creeping
        # never overshoot the point where the reference comes to rest: cap the acceleration at
        # the constant deceleration that stops exactly there
        stop = ref.stop_point()
        if stop is not None and s.speed > 0.0:
            d = float(np.dot(stop - p, fwd))
            need = s.speed ** 2 / (2.0 * max(d, 1e-3))  # [m/s^2] to stop exactly at the point
            if d <= 0.05:
                accel = -cfg.max_decel
            elif need > 0.5:  # below that the PD on position brings it in gently
                accel = min(accel, -need)
        # pure pursuit on the reference point lookahead_time ahead (at least min_lookahead metres away)
        t_la = time + cfg.lookahead_time
        target = ref.position(t_la)
        if np.linalg.norm(target - p) < cfg.min_lookahead:
            # the first reference point at least min_lookahead away (bounded: only the samples
            # ahead, never a walk in time steps over a long hold at the end)
            ahead = np.flatnonzero(ref.t > t_la)
            far = ahead[np.linalg.norm(ref.xy[ahead] - p, axis=1) >= cfg.min_lookahead] if len(ahead) else ahead
            target = ref.xy[far[0]] if len(far) else ref.xy[-1]
        d = target - p
        dist = float(np.linalg.norm(d))
        if dist < 0.5 or (v_ref < 0.05 and s.speed < 0.5):
            kappa = self.curvature  # at standstill hold the wheel
        else:
            alpha = float(np.arctan2(d[1], d[0]) - s.heading)
            alpha = (alpha + np.pi) % (2 * np.pi) - np.pi
            kappa = 2.0 * np.sin(alpha) / dist
            if abs(alpha) > np.pi / 2:  # target behind: it is the stop point we passed -> brake
                accel = min(accel, -cfg.max_decel * 0.5)
                kappa = self.curvature
        return accel, kappa

    def step(self, time: float, dt: float) -> BicycleState:
        """Advance the model by ``dt`` [s] from ``time`` [s]; returns the new state."""
        cfg, s = self.cfg, self.state
        accel, kappa = self._controls(time)
        # limits: jerk, acceleration, speed >= 0
        accel = float(np.clip(accel, s.accel - cfg.max_jerk * dt, s.accel + cfg.max_jerk * dt))
        accel = float(np.clip(accel, -cfg.max_decel, cfg.max_accel))
        v0 = s.speed
        v1 = float(np.clip(v0 + accel * dt, 0.0, cfg.max_speed))
        accel = (v1 - v0) / dt
        # steering: curvature limit via the steering angle, steering-rate limit
        steer_des = float(np.arctan(np.clip(kappa, -cfg.max_curvature, cfg.max_curvature) * cfg.wheelbase))
        steer = float(np.clip(steer_des, s.steer - cfg.max_steer_rate * dt, s.steer + cfg.max_steer_rate * dt))
        k = np.tan(steer) / cfg.wheelbase
        ds = 0.5 * (v0 + v1) * dt
        dh = k * ds
        if abs(dh) < 1e-9:
            x = s.x + ds * np.cos(s.heading)
            y = s.y + ds * np.sin(s.heading)
        else:  # exact arc
            r = 1.0 / k
            x = s.x + r * (np.sin(s.heading + dh) - np.sin(s.heading))
            y = s.y - r * (np.cos(s.heading + dh) - np.cos(s.heading))
        heading = (s.heading + dh + np.pi) % (2 * np.pi) - np.pi
        self.yaw_rate = dh / dt
        self.state = BicycleState(float(x), float(y), float(heading), v1, accel, steer)
        return self.state
