"""Users of the episode loop: simulated users with device profiles, replay and recording."""

from sctc.users.factory import USER_SPECS, make_user
from sctc.users.intents import Intent
from sctc.users.profiles import PROFILES, SEMG, SPACEMOUSE, Profile, get_profile
from sctc.users.replay import Recording, RecordingUser, ReplayUser, load_recording, save_recording
from sctc.users.simulated import MODES, SimulatedUser
from sctc.users.tasks import make_intent

__all__ = [
    "MODES",
    "PROFILES",
    "SEMG",
    "SPACEMOUSE",
    "USER_SPECS",
    "Intent",
    "Profile",
    "Recording",
    "RecordingUser",
    "ReplayUser",
    "SimulatedUser",
    "get_profile",
    "load_recording",
    "make_intent",
    "make_user",
    "save_recording",
]
