"""Named scenarios. Each builder lays out a world from the generator's random stream.

Geometry is a pinhole camera of horizontal field of view ``HFOV_DEG`` (FLIR A35 with its 9 mm
lens: 48 x 39 degrees), so a body's pixel size follows from its distance and the output
resolution, and the same preset looks the same at 320x256 and 640x512. A person standing at
distance ``d`` has their feet at ``horizon_y + focal_px * camera_height_m / d``.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import cv2
import numpy as np

from thermscout.synth import environment as env
from thermscout.synth.body import CLOTHING_K_RANGE, SKIN_K_RANGE
from thermscout.synth.camera import Segment, trajectory
from thermscout.synth.scene import BodySpec, SceneSpec
from thermscout.synth.sensor import SensorModel
from thermscout.synth.vitals import Vitals

HFOV_DEG = 48.0
MARGIN_PX = 24  # world border around the view, room for jitter and bobbing
C = 273.15


@dataclass(frozen=True)
class Preset:
    name: str
    description: str
    fps: float
    n_frames: int
    size: tuple[int, int]
    build: Callable[[Ctx], SceneSpec]
    layout_overrides: tuple[str, ...] = ("ambient_k",)  # keys the builder itself reads


@dataclass
class Ctx:
    rng: np.random.Generator
    name: str
    size: tuple[int, int]
    fps: float
    n_frames: int
    overrides: dict = field(default_factory=dict)

    def pick(self, key: str, draw: Callable[[], float]) -> float:
        """An override if given, else a draw (the draw is made either way, so overriding one
        value leaves every other random choice of the scene unchanged)."""
        value = draw()
        return float(self.overrides[key]) if key in self.overrides else value

    @property
    def focal_px(self) -> float:
        return self.size[0] / 2.0 / np.tan(np.radians(HFOV_DEG / 2.0))

    @property
    def duration_s(self) -> float:
        return self.n_frames / self.fps

    def world(self, extra_w: int = 0, extra_h: int = 0) -> tuple[int, int]:
        w, h = self.size
        return h + 2 * MARGIN_PX + extra_h, w + 2 * MARGIN_PX + extra_w

    def px(self, fx: float, fy: float) -> tuple[float, float]:
        """World pixels of a point given as a fraction of the (unpanned) view."""
        return MARGIN_PX + fx * self.size[0], MARGIN_PX + fy * self.size[1]

    def ground_y(self, distance_m: float, horizon: float, camera_height_m: float) -> float:
        return MARGIN_PX + horizon * self.size[1] + self.focal_px * camera_height_m / distance_m


def skin_k(rng: np.random.Generator, ambient_k: float) -> float:
    """Exposed skin: ~33-35 C indoors, warmer in warm rooms, cooler in the cold (face at 5 C
    air ~30-31 C; Fernandez-Cuevas et al. 2015)."""
    base = 306.9 + 0.12 * (ambient_k - 295.0) + rng.normal(0.0, 0.4)
    return float(np.clip(base, SKIN_K_RANGE[0] - 2.5, SKIN_K_RANGE[1]))


def clothing_k(rng: np.random.Generator, ambient_k: float, skin: float) -> float:
    """Clothing surface between air and skin: T_amb + k (T_skin - T_amb), k 0.35-0.65 by
    insulation (ISO 9920 clothing-area heat balance, simplified)."""
    t = ambient_k + rng.uniform(0.35, 0.65) * (skin - ambient_k)
    if ambient_k > 290.0 and skin > CLOTHING_K_RANGE[0]:  # indoors: keep to the measured range
        t = min(max(t, CLOTHING_K_RANGE[0]), max(CLOTHING_K_RANGE[1], ambient_k + 0.3))
    return float(t)


def person(ctx: Ctx, pid: int, pose: str, distance_m: float, path, ambient_k: float, *,
           alive: bool = True, dead_skin_dk: float | None = None, **kw) -> BodySpec:
    rng = ctx.rng
    height = float(rng.uniform(1.55, 1.90))
    if alive:
        vitals = Vitals(heart_rate_bpm=float(rng.uniform(60, 100)),
                        breath_rate_bpm=float(rng.uniform(12, 20)),
                        pulse_amplitude_k=float(rng.uniform(0.03, 0.08)))
        skin = skin_k(rng, ambient_k)
        cloth = clothing_k(rng, ambient_k, skin)
    else:
        vitals = Vitals(heart_rate_bpm=None, breath_rate_bpm=None, pulse_amplitude_k=0.0)
        # a body hours after death: skin a few kelvin above the air and still cooling
        skin = ambient_k + (dead_skin_dk if dead_skin_dk is not None else rng.uniform(4.0, 6.0))
        cloth = ambient_k + 0.5 * (skin - ambient_k)
    return BodySpec(
        id=pid, pose=pose, height_m=height, distance_m=distance_m, path=tuple(path),
        vitals=vitals, skin_k=skin, clothing_k=cloth,
        hair_k=ambient_k + 0.45 * (skin - ambient_k), shoe_k=ambient_k + 0.2 * (cloth - ambient_k),
        cooling=not alive, **kw,
    )


def walker(ctx: Ctx, pid: int, distance_m: float, t0: float, x0: float, direction: int,
           ground_y: float, ambient_k: float, speed_m_s: float | None = None,
           pose: str = "walking") -> BodySpec:
    """Someone crossing at ``distance_m`` from ``x0`` (fraction of view) at 1.0-1.6 m/s."""
    rng = ctx.rng
    v = speed_m_s or float(rng.uniform(1.0, 1.6))
    ppm = ctx.focal_px / distance_m
    x_start = ctx.px(x0, 0)[0]
    t1 = ctx.duration_s + 1.0
    x_end = x_start + direction * v * ppm * (t1 - t0)
    return person(ctx, pid, pose, distance_m, [(t0, x_start, ground_y), (t1, x_end, ground_y)],
                  ambient_k)


def animal(ctx: Ctx, aid: int, distance_m: float, path, ambient_k: float,
           length_m: float = 0.8) -> BodySpec:
    """A dog (or cat with a short ``length_m``): fur 25-33 C, eyes/nose warmer."""
    fur = ambient_k + float(ctx.rng.uniform(0.4, 0.6)) * (311.0 - ambient_k)
    return BodySpec(id=aid, pose="walking", height_m=length_m, distance_m=distance_m,
                    path=tuple(path), vitals=Vitals(heart_rate_bpm=None, breath_rate_bpm=None),
                    skin_k=fur + 3.0, clothing_k=fur, hair_k=fur, shoe_k=fur, kind="animal")


# --------------------------------------------------------------------------------------------


def _victim_rubble(ctx: Ctx) -> SceneSpec:
    """Collapsed building, camera at ~1.3 m from a buried victim; a hot pipe; a dead body."""
    rng = ctx.rng
    w, h = ctx.size
    amb = ctx.pick("ambient_k", lambda: rng.uniform(286.0, 295.0))
    shape = ctx.world()
    bg = env.indoor(rng, shape, amb, floor_y=int(MARGIN_PX + 0.18 * h))
    env.rubble(rng, bg, None, (0, int(MARGIN_PX + 0.15 * h), shape[1], shape[0]), amb,
               pieces=int(0.012 * w * h), size_px=(0.02 * w, 0.08 * w))
    negs = [env.pipe(bg, ctx.px(-0.05, 0.12), ctx.px(1.05, 0.2), 0.018 * h,
                     float(rng.uniform(318.0, 338.0)), amb)]
    # the victim lies head up-right, body down-left under a rubble pile
    victim_d = ctx.pick("distance_m", lambda: rng.uniform(1.2, 1.5))
    ppm = ctx.focal_px / victim_d
    height = 1.7
    roll = float(rng.uniform(-68.0, -56.0))
    head_xy = np.array(ctx.px(0.42 + rng.uniform(-0.04, 0.04), 0.36 + rng.uniform(-0.03, 0.03)))
    up = np.array([np.sin(np.radians(-roll)), -np.cos(np.radians(-roll))])  # image direction
    origin = head_xy - 0.935 * height * ppm * up
    victim = person(ctx, 1, "buried", victim_d, [(0.0, *origin), (ctx.duration_s + 1, *origin)],
                    amb, roll_deg=roll, mirror=False, arm_raise_deg=110.0,
                    elbow_deg=-110.0)
    victim.height_m = height
    victim.vitals = Vitals(
        heart_rate_bpm=float(rng.uniform(62, 98)), breath_rate_bpm=float(rng.uniform(12, 20)),
        pulse_amplitude_k=float(rng.uniform(0.03, 0.08)), chest_excursion_m=0.003)
    # a rubble pile over everything below a line across the lower chest, its edge broken by
    # chunks that reach up onto the chest
    chest_xy = head_xy - 0.24 * height * ppm * up
    normal = np.array([up[1], -up[0]])
    pile = [chest_xy + normal * 2 * w, chest_xy - normal * 2 * w]
    pile += [pile[1] - up * 2 * w, pile[0] - up * 2 * w]
    mask = np.zeros(shape, np.uint8)
    cv2.fillConvexPoly(mask, np.round(np.asarray(pile) * 16).astype(np.int32), 255, cv2.LINE_AA, 4)
    rub_t = bg.copy()
    rub_a = np.zeros(shape, np.float32)
    env.rubble(rng, rub_t, rub_a, (0, 0, shape[1], shape[0]), amb, pieces=int(0.02 * w * h),
               size_px=(0.03 * w, 0.1 * w))
    yy, xx = np.mgrid[0:shape[0], 0:shape[1]].astype(np.float32)
    above = (xx - chest_xy[0]) * up[0] + (yy - chest_xy[1]) * up[1]  # px above the line
    band = (above < 0.05 * w).astype(np.float32)
    fg_a = np.maximum(mask.astype(np.float32) / 255.0, rub_a * band)
    layers = [env.Layer(rub_t, fg_a, 1.1)]
    # the dead body lies on the rubble further back, lower right
    dead_d = float(rng.uniform(3.2, 4.0))
    dx, dy = ctx.px(0.98, 0.86)
    dead = person(ctx, 2, "lying", dead_d, [(0.0, dx, dy), (ctx.duration_s + 1, dx, dy)], amb,
                  alive=False, roll_deg=90.0, mirror=False)
    traj = trajectory(rng, ctx.n_frames, ctx.fps, start_xy=(MARGIN_PX, MARGIN_PX))
    sensor = SensorModel(ffc_times_s=(26.0,))
    return SceneSpec(ctx.name, ctx.size, ctx.fps, ctx.n_frames, amb, bg, layers, negs,
                     [victim, dead], traj, sensor, ctx.focal_px, victim.vitals.pulse_amplitude_k)


def _surveillance_still(ctx: Ctx) -> SceneSpec:
    """Fixed camera over a hall: people walk across, one stands, one sits; warm fixtures."""
    rng = ctx.rng
    w, h = ctx.size
    amb = ctx.pick("ambient_k", lambda: rng.uniform(292.0, 296.0))
    shape = ctx.world()
    horizon, cam_h = 0.32, 2.5
    floor_y = int(ctx.ground_y(22.0, horizon, cam_h))
    bg = env.indoor(rng, shape, amb, floor_y=floor_y)
    negs = [
        env.radiator(rng, bg, (int(ctx.px(0.62, 0)[0]), floor_y - int(0.12 * h), int(0.12 * w),
                               int(0.08 * h)), float(rng.uniform(318.0, 338.0)), amb),
        env.lamp(bg, ctx.px(0.3, 0.06), 0.012 * w, float(rng.uniform(390.0, 470.0)), amb),
        env.pipe(bg, ctx.px(-0.05, 0.16), ctx.px(1.05, 0.16), 0.01 * h,
                 float(rng.uniform(315, 335)), amb),
    ]
    pillar_t = np.zeros(shape, np.float32)
    pillar_a = np.zeros(shape, np.float32)
    px0 = int(ctx.px(0.78, 0)[0])
    pillar_t[:, px0:px0 + int(0.06 * w)] = amb + 0.4
    pillar_a[:, px0:px0 + int(0.06 * w)] = 1.0
    layers = [env.Layer(pillar_t, pillar_a, 7.0)]
    T = ctx.duration_s
    people = []
    plans = [(9.0, 0.05 * T, -0.15, 1), (13.0, 0.25 * T, 1.15, -1), (7.5, 0.45 * T, -0.2, 1),
             (16.0, 0.0, 0.55, 1)]
    for k, (d, t0, x0, sgn) in enumerate(plans, start=1):
        people.append(walker(ctx, k, d, t0, x0, sgn, ctx.ground_y(d, horizon, cam_h), amb))
    d = 11.0
    sx, sy = ctx.px(0.2, 0)[0], ctx.ground_y(d, horizon, cam_h)
    people.append(person(ctx, 5, "standing", d, [(0.0, sx, sy), (T + 1, sx, sy)], amb))
    d = 8.5
    sx, sy = ctx.px(0.45, 0)[0], ctx.ground_y(d, horizon, cam_h)
    people.append(person(ctx, 6, "sitting", d, [(0.0, sx, sy), (T + 1, sx, sy)], amb, mirror=True))
    traj = trajectory(rng, ctx.n_frames, ctx.fps, start_xy=(MARGIN_PX, MARGIN_PX), jitter_px=0.05)
    sensor = SensorModel(ffc_times_s=(0.75 * T,))
    return SceneSpec(ctx.name, ctx.size, ctx.fps, ctx.n_frames, amb, bg, layers, negs, people,
                     traj, sensor, ctx.focal_px, 0.05)


def _patrol_moving(ctx: Ctx) -> SceneSpec:
    """A robot drives through a damaged building, stopping twice; people and warm machinery."""
    rng = ctx.rng
    w, h = ctx.size
    T = ctx.duration_s
    amb = ctx.pick("ambient_k", lambda: rng.uniform(284.0, 292.0))
    speed = 0.09 * w  # px/s of pan
    segs = (Segment(0.15 * T, 0.45 * T, speed, 0.0), Segment(0.6 * T, 0.9 * T, speed, 0.01 * h))
    pan = int(speed * 0.3 * T * 2) + 8
    shape = ctx.world(extra_w=pan, extra_h=int(0.01 * h * 0.3 * T) + 4)
    horizon, cam_h = 0.38, 0.6
    floor_y = int(ctx.ground_y(15.0, horizon, cam_h))
    bg = env.indoor(rng, shape, amb, floor_y=floor_y)
    env.rubble(rng, bg, None, (0, floor_y, shape[1], shape[0] - floor_y), amb,
               pieces=int(0.004 * shape[0] * shape[1]), size_px=(0.01 * w, 0.05 * w))
    wx = shape[1]
    negs = [
        env.engine(rng, bg, (int(0.55 * wx), floor_y - int(0.1 * h), int(0.14 * w), int(0.12 * h)),
                   float(rng.uniform(335.0, 365.0)), amb),
        env.pipe(bg, (0, ctx.px(0, 0.1)[1]), (wx, ctx.px(0, 0.14)[1]), 0.012 * h,
                 float(rng.uniform(320.0, 345.0)), amb),
        env.lamp(bg, (0.3 * wx, ctx.px(0, 0.05)[1]), 0.01 * w, float(rng.uniform(400.0, 480.0)),
                 amb),
    ]
    pil_t = np.zeros(shape, np.float32)
    pil_a = np.zeros(shape, np.float32)
    x0 = int(0.42 * wx)
    pil_t[:, x0:x0 + int(0.07 * w)] = amb - 0.5
    pil_a[:, x0:x0 + int(0.07 * w)] = 1.0
    layers = [env.Layer(pil_t, pil_a, 3.0)]
    people = []
    d = 7.0
    gy = ctx.ground_y(d, horizon, cam_h)
    people.append(person(ctx, 1, "standing", d, [(0, 0.35 * wx, gy), (T + 1, 0.35 * wx, gy)], amb))
    d = 9.0
    gy = ctx.ground_y(d, horizon, cam_h)
    people.append(person(ctx, 2, "walking", d, [(0.1 * T, 0.95 * wx, gy), (T + 1, 0.45 * wx, gy)],
                         amb))
    d = 5.0
    gy = ctx.ground_y(d, horizon, cam_h)
    people.append(person(ctx, 3, "crawling", d, [(0, 0.7 * wx, gy), (T + 1, 0.78 * wx, gy)], amb))
    d = 6.0
    gy = ctx.ground_y(d, horizon, cam_h)
    people.append(person(ctx, 4, "sitting", d, [(0, 0.12 * wx, gy), (T + 1, 0.12 * wx, gy)], amb))
    traj = trajectory(rng, ctx.n_frames, ctx.fps, start_xy=(MARGIN_PX, MARGIN_PX), segments=segs)
    sensor = SensorModel(ffc_times_s=(0.5 * T,), drift_k_s=0.006)
    return SceneSpec(ctx.name, ctx.size, ctx.fps, ctx.n_frames, amb, bg, layers, negs, people,
                     traj, sensor, ctx.focal_px, 0.05)


def _crowd_night(ctx: Ctx) -> SceneSpec:
    """A street at night, air 0-8 C: many people cross at 8-30 m; a warm car, a dog, a lamp."""
    rng = ctx.rng
    w, h = ctx.size
    T = ctx.duration_s
    amb = ctx.pick("ambient_k", lambda: rng.uniform(273.5, 281.0))
    shape = ctx.world()
    horizon, cam_h = 0.42, 4.0
    hy = int(ctx.ground_y(1e9, horizon, cam_h))
    bg = env.outdoor_night(rng, shape, amb, horizon_y=hy)
    d_car = 14.0
    car_y = ctx.ground_y(d_car, horizon, cam_h)
    car_w, car_h = int(4.2 * ctx.focal_px / d_car), int(1.4 * ctx.focal_px / d_car)
    negs = [
        env.engine(rng, bg, (int(ctx.px(0.62, 0)[0]), int(car_y - car_h), car_w, car_h),
                   float(rng.uniform(330.0, 360.0)), amb),
        env.lamp(bg, ctx.px(0.15, 0.12), 0.01 * w, float(rng.uniform(420.0, 500.0)), amb),
    ]
    people = []
    pid = 1
    for k in range(9):
        d = float(rng.uniform(8.0, 30.0))
        t0 = float(rng.uniform(-0.3, 0.8) * T)
        sgn = 1 if rng.uniform() < 0.5 else -1
        x0 = -0.1 if sgn > 0 else 1.1
        if t0 < 0:  # already in view at the start
            x0, t0 = float(rng.uniform(0.1, 0.9)), 0.0
        people.append(walker(ctx, pid, d, t0, x0, sgn, ctx.ground_y(d, horizon, cam_h), amb))
        pid += 1
    for fx, d in ((0.3, 12.0), (0.34, 12.5)):  # two people talking
        gx, gy = ctx.px(fx, 0)[0], ctx.ground_y(d, horizon, cam_h)
        people.append(person(ctx, pid, "standing", d, [(0, gx, gy), (T + 1, gx, gy)], amb,
                             mirror=fx > 0.32))
        pid += 1
    d_dog = 10.0
    gy = ctx.ground_y(d_dog, horizon, cam_h)
    ppm = ctx.focal_px / d_dog
    x0 = ctx.px(1.1, 0)[0]
    people.append(animal(ctx, 1, d_dog, [(0.1 * T, x0, gy), (T + 1, x0 - 1.8 * ppm * 0.9 * T, gy)],
                         amb))
    traj = trajectory(rng, ctx.n_frames, ctx.fps, start_xy=(MARGIN_PX, MARGIN_PX), jitter_px=0.1)
    sensor = SensorModel(netd_k=0.06, ffc_times_s=(0.6 * T,))
    return SceneSpec(ctx.name, ctx.size, ctx.fps, ctx.n_frames, amb, bg, [], negs, people, traj,
                     sensor, ctx.focal_px, 0.05)


def _warm_room(ctx: Ctx) -> SceneSpec:
    """A hot room (air 31-35 C): skin barely warmer than the walls, hotter radiators and a cat."""
    rng = ctx.rng
    w, h = ctx.size
    T = ctx.duration_s
    amb = ctx.pick("ambient_k", lambda: rng.uniform(304.0, 308.0))
    shape = ctx.world()
    horizon, cam_h = 0.3, 2.2
    floor_y = int(ctx.ground_y(9.0, horizon, cam_h))
    bg = env.indoor(rng, shape, amb, floor_y=floor_y)
    negs = [
        env.radiator(rng, bg, (int(ctx.px(0.05, 0)[0]), floor_y - int(0.22 * h), int(0.16 * w),
                               int(0.14 * h)), float(rng.uniform(325.0, 345.0)), amb),
        env.pipe(bg, ctx.px(0.6, -0.05), ctx.px(0.6, 0.5), 0.012 * h, float(rng.uniform(318, 340)),
                 amb),
        env.lamp(bg, ctx.px(0.85, 0.08), 0.012 * w, float(rng.uniform(390.0, 460.0)), amb),
    ]
    people = []
    d = 4.5
    gx, gy = ctx.px(0.32, 0)[0], ctx.ground_y(d, horizon, cam_h)
    people.append(person(ctx, 1, "sitting", d, [(0, gx, gy), (T + 1, gx, gy)], amb))
    d = 5.5
    gx, gy = ctx.px(0.95, 0)[0], ctx.ground_y(d, horizon, cam_h)
    people.append(person(ctx, 2, "lying", d, [(0, gx, gy), (T + 1, gx, gy)], amb, roll_deg=90.0,
                         mirror=False))
    d = 6.5
    gy = ctx.ground_y(d, horizon, cam_h)
    people.append(person(ctx, 3, "walking", d, [(0.2 * T, ctx.px(1.15, 0)[0], gy),
                                                (T + 1, ctx.px(1.15, 0)[0] - 1.1 * 0.8 * T *
                                                 ctx.focal_px / d, gy)], amb))
    d = 4.0
    gy = ctx.ground_y(d, horizon, cam_h)
    ppm = ctx.focal_px / d
    people.append(animal(ctx, 1, d, [(0, ctx.px(0.5, 0)[0], gy),
                                     (T + 1, ctx.px(0.5, 0)[0] + 0.25 * ppm * T, gy)],
                         amb, length_m=0.45))
    traj = trajectory(rng, ctx.n_frames, ctx.fps, start_xy=(MARGIN_PX, MARGIN_PX))
    sensor = SensorModel(ffc_times_s=(0.5 * T,))
    return SceneSpec(ctx.name, ctx.size, ctx.fps, ctx.n_frames, amb, bg, [], negs, people, traj,
                     sensor, ctx.focal_px, 0.05)


def _vitals_closeup(ctx: Ctx) -> SceneSpec:
    """One still person 1.1-1.5 m away, head to chest filling the view (paper 000, fig. 6),
    a hot pipe beside them (warm, pulse-less), one FFC half-way."""
    rng = ctx.rng
    w, h = ctx.size
    T = ctx.duration_s
    amb = ctx.pick("ambient_k", lambda: rng.uniform(291.0, 297.0))
    d = ctx.pick("distance_m", lambda: rng.uniform(1.1, 1.5))
    pose = str(ctx.overrides.get("pose", "standing"))
    if pose not in ("standing", "lying"):
        raise ValueError(f"vitals-closeup poses are standing and lying, got {pose!r}")
    shape = ctx.world()
    bg = env.indoor(rng, shape, amb, floor_y=int(MARGIN_PX + 0.9 * h))
    negs = [env.pipe(bg, ctx.px(0.9, -0.1), ctx.px(0.93, 1.1), 0.03 * w,
                     float(rng.uniform(312.0, 325.0)), amb)]
    ppm = ctx.focal_px / d
    height = float(rng.uniform(1.6, 1.85))
    if pose == "standing":
        head = np.array(ctx.px(0.45, 0.27))
        origin = head + np.array([0.0, 0.935 * height * ppm])
        kw: dict = {}
    else:  # lying on the back, seen from above, head to the right
        head = np.array(ctx.px(0.62, 0.42))
        origin = head - np.array([0.935 * height * ppm, 0.0])
        kw = {"roll_deg": -90.0}
    subject = person(ctx, 1, "supine" if pose == "lying" else "standing", d,
                     [(0.0, *origin), (T + 1, *origin)], amb, mirror=False, **kw)
    subject.height_m = height
    traj = trajectory(rng, ctx.n_frames, ctx.fps, start_xy=(MARGIN_PX, MARGIN_PX))
    sensor = SensorModel(ffc_times_s=(0.5 * T,))
    return SceneSpec(ctx.name, ctx.size, ctx.fps, ctx.n_frames, amb, bg, [], negs, [subject],
                     traj, sensor, ctx.focal_px, subject.vitals.pulse_amplitude_k)


PRESETS: dict[str, Preset] = {
    p.name: p
    for p in (
        Preset("surveillance-still",
               "fixed camera over a hall at ~21 C: four people walk across (entering and "
               "leaving, one behind a pillar), one stands, one sits; radiator, lamp, hot pipe",
               30.0, 600, (320, 256), _surveillance_still),
        Preset("patrol-moving",
               "robot drives through a damaged building (pan, bobbing, two stops): standing, "
               "walking, crawling and sitting people; engine block, hot pipe, lamp",
               30.0, 600, (320, 256), _patrol_moving),
        Preset("victim-rubble",
               "still robot 1.3 m from a partly buried living victim (head, neck, raised hand "
               "visible; pulse 30-80 mK, breathing); a hot pipe; a dead body cooling",
               30.0, 900, (320, 256), _victim_rubble, ("ambient_k", "distance_m")),
        Preset("crowd-night",
               "street at night, air 0-8 C: eleven people at 8-30 m, most crossing; "
               "a warm car engine, a dog, a street lamp, a cold sky",
               30.0, 600, (320, 256), _crowd_night),
        Preset("warm-room",
               "hot room, air 31-35 C (low contrast): sitting, lying and walking people; "
               "radiator, hot pipe, lamp and a cat",
               30.0, 600, (320, 256), _warm_room),
        Preset("vitals-closeup",
               "one still person 1.1-1.5 m away (head to chest in view; pose standing or "
               "lying), a hot pipe beside them, an FFC half-way; for heart-rate tests",
               30.0, 750, (320, 256), _vitals_closeup, ("ambient_k", "distance_m", "pose")),
    )
}
