"""A runtime-only closed loop for testing users' decisions: the bundled skill's runtime
moves the target, the end-effector is the target, objects are fixed (a held object moves
rigidly with the hand). No physics: this checks decisions, not the simulation."""

from __future__ import annotations

import numpy as np

from sctc.codegen import compile_skill
from sctc.geometry.spatial import euler_pose, inv
from sctc.paths import skills_dir
from sctc.runtime import UserInput, World, bind
from sctc.runtime.mapping import phase_mapping
from sctc.users.observation import Observation
from sctc.verify import check_file

_COMPILED: dict = {}


def compiled(name: str):
    if name not in _COMPILED:
        res = check_file(skills_dir() / f"{name}.sct")
        assert res.skill is not None, f"{name}.sct does not compile"
        _COMPILED[name] = compile_skill(res.skill)
    return _COMPILED[name]


def P(xyz, rpy=(0.0, 0.0, 0.0)) -> np.ndarray:
    return euler_pose(xyz, rpy)


def _bottle_frames() -> dict[str, np.ndarray]:
    """The frames the skill's `bottle` class gives the held object (the object database)."""
    from sctc.episode.perception import frame_offset
    from sctc.objects.db import load_db

    db = load_db()
    return {f: frame_offset(db, "bottle", f) for f in ("tip", "opening", "grasp")} | {
        "origin": np.eye(4)
    }


TH_FRAMES = _bottle_frames()
T_TH_GRASP = TH_FRAMES.pop("grasp")


class PourLoop:
    """Pour water with the thermos in the hand and a mug on a table; ``liquid`` is set by the
    test (no liquid physics)."""

    def __init__(self, thermos=(0.75, -0.25, 0.80), mug=(0.85, -0.05, 0.75)):
        th = P(thermos)
        self.T_ee_obj = inv(T_TH_GRASP)
        self.mug = P(mug)
        ee = th @ T_TH_GRASP
        world = World({"grasped": th, "target": self.mug}, {"grasped": self.T_ee_obj})
        self.rt = bind(compiled("pour_water"), world, ee)
        self.liquid = {"in_target": 0.0, "in_source": 1.0, "spilled": 0.0}
        self.t = 0.0

    def observe(self, control: str = "shared") -> Observation:
        H = self.rt.target_pose
        th = H @ self.T_ee_obj
        frames = {f"thermos.{k}": th @ v for k, v in TH_FRAMES.items()}
        frames["mug.opening"] = self.mug @ P((0, 0, 0.1))
        frames["mug.origin"] = self.mug
        frames["ee.tcp"] = H
        frames["wheelchair.origin"] = np.eye(4)
        outcome = {
            "kind": "liquid",
            "value": self.liquid["in_target"],
            "goal": 0.8,
            "done": False,
            "source": "thermos",
            "target": "mug",
            "spilled": self.liquid["spilled"],
        }
        return Observation(
            self.t,
            self.rt.phase,
            tuple(p.name for p in self.rt.skill.phases),
            None,
            frames,
            dict(self.liquid),
            H,
            phase_mapping(self.rt),
            False,
            "pour_water",
            control,
            self.rt.skill.phases[self.rt.phase_index].exits,
            {"grasped": "thermos", "target": "mug"},
            (outcome,),
        )

    def step(self, cmd, cycles: int = 10):
        """Apply ``cmd`` for ``cycles`` runtime cycles (1 ms each)."""
        r = None
        for _ in range(cycles):
            r = self.rt.step(UserInput(cmd.channels, cmd.trigger))
            self.t += self.rt.cfg.dt
        return r


class ManualPourLoop(PourLoop):
    """The same scene under the episode's manual control (``sctc.episode.manual``)."""

    def __init__(self, **kw):
        super().__init__(**kw)
        from sctc.episode.manual import ManualControl

        self.mc = ManualControl(self.rt.target_pose, closed=True)

    def observe(self, control: str = "manual") -> Observation:
        H = self.mc.H.copy()
        th = H @ self.T_ee_obj
        frames = {f"thermos.{k}": th @ v for k, v in TH_FRAMES.items()}
        frames["mug.opening"] = self.mug @ P((0, 0, 0.1))
        frames["mug.origin"] = self.mug
        frames["ee.tcp"] = H
        frames["wheelchair.origin"] = np.eye(4)
        outcome = {
            "kind": "liquid",
            "value": self.liquid["in_target"],
            "goal": 0.8,
            "done": False,
            "source": "thermos",
            "target": "mug",
            "spilled": self.liquid["spilled"],
        }
        # the user's plan is the skill (sctc.users.plan): it sees the hand and the objects
        return Observation(
            self.t,
            f"manual:{self.mc.mode}",
            (),
            None,
            frames,
            dict(self.liquid),
            H,
            self.mc.mapping(np.eye(4)),
            False,
            "pour_water",
            "manual",
            (),
            {"grasped": "thermos", "target": "mug"},
            (outcome,),
            {"grasped": True, "target": False},
            self.mc.closed,
            self.rt.skill,
        )

    def step(self, cmd, cycles: int = 10):
        for _ in range(cycles):
            self.mc.step(cmd.channels, cmd.switch_mode, self.t, np.eye(4), 1e-3)
            self.t += 1e-3
