"""Suite-wide setup: MuJoCo renders headless (EGL) unless the environment chose a backend;
it must be set before the first ``import mujoco``."""

import os

os.environ.setdefault("MUJOCO_GL", "egl")
