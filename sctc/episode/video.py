"""Episode video: offscreen frames from ``mujoco.Renderer`` saved as PNGs and an animated GIF
(no video encoder is needed; imageio/ffmpeg are not dependencies). Headless machines need
``MUJOCO_GL=egl`` (or ``osmesa``) in the environment before Python starts."""

from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np

from sctc.sim import Simulation


class VideoError(RuntimeError):
    """No OpenGL context for offscreen rendering; the message says how to get one."""


class VideoWriter:
    """Renders ``sim`` every ``1/fps`` [s] of simulated time into ``out_dir/frames``."""

    def __init__(
        self, sim: Simulation, out_dir: Path, fps: float = 10.0, size: tuple[int, int] = (480, 360)
    ) -> None:
        try:
            self.renderer = mujoco.Renderer(sim.model, height=size[1], width=size[0])
        except Exception as exc:  # noqa: BLE001 - GL setup fails in many ways
            raise VideoError(
                f"cannot render offscreen ({exc}); set MUJOCO_GL=egl (Debian: libegl1, "
                "libegl-mesa0) before starting Python, or run without video"
            ) from exc
        self.sim = sim
        self.period = 1.0 / fps
        self.fps = fps
        self.dir = Path(out_dir) / "frames"
        self.dir.mkdir(parents=True, exist_ok=True)
        self.camera = mujoco.MjvCamera()
        # behind the user's left shoulder, looking at the workspace ahead of the chair
        self.camera.distance, self.camera.azimuth, self.camera.elevation = 2.2, -35.0, -25.0
        self.next_t = 0.0
        self.frames: list[np.ndarray] = []

    def maybe_frame(self, t: float) -> None:
        """Render when ``t`` [s] has reached the next frame time."""
        if t + 1e-9 < self.next_t:
            return
        self.next_t += self.period
        Hc = self.sim.state().H_chair
        self.camera.lookat[:] = Hc[:3, :3] @ np.array([0.7, -0.2, 0.9]) + Hc[:3, 3]
        self.camera.azimuth = -35.0 + float(np.degrees(np.arctan2(Hc[1, 0], Hc[0, 0])))
        self.renderer.update_scene(self.sim.data, self.camera)
        img = self.renderer.render()
        self.frames.append(img[::2, ::2].copy())  # the GIF at half size
        from PIL import Image

        Image.fromarray(img).save(self.dir / f"{len(self.frames) - 1:05d}.png")

    def close(self) -> Path | None:
        """Write ``video.gif`` next to ``frames/``; returns its path (None without frames)."""
        self.renderer.close()
        if not self.frames:
            return None
        from PIL import Image

        imgs = [Image.fromarray(f) for f in self.frames]
        path = self.dir.parent / "video.gif"
        imgs[0].save(path, save_all=True, append_images=imgs[1:],
                     duration=int(1000 / self.fps), loop=0)  # fmt: skip
        return path
