"""Episode video: offscreen frames from ``mujoco.Renderer`` encoded as an H.264 MP4 at real
time (``fps`` frames per simulated second, played at ``fps``) through imageio-ffmpeg, the
``video`` extra (``pip install 'sctc[video]'``). Headless machines need ``MUJOCO_GL=egl``
(or ``osmesa``) in the environment before Python starts."""

from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np

from sctc.errors import SctcError
from sctc.sim import Simulation


class VideoError(SctcError, RuntimeError):
    """No encoder or no OpenGL context; the message says how to get one."""


def _encoder():
    try:
        import imageio_ffmpeg
    except ImportError as exc:
        raise VideoError(
            "--video writes an MP4 through imageio-ffmpeg: pip install 'sctc[video]' "
            "(or pip install imageio-ffmpeg)"
        ) from exc
    return imageio_ffmpeg


class VideoWriter:
    """Renders ``sim`` every ``1/fps`` [s] of simulated time into the MP4 at ``path``
    (default ``out_dir/video.mp4``)."""

    def __init__(
        self,
        sim: Simulation,
        out_dir: Path,
        fps: float = 25.0,
        size: tuple[int, int] = (640, 480),
        path: str | Path | None = None,
    ) -> None:
        ff = _encoder()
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
        self.path = Path(path) if path is not None else Path(out_dir) / "video.mp4"
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._gen = ff.write_frames(
            str(self.path),
            size,
            fps=fps,
            codec="libx264",
            pix_fmt_out="yuv420p",
            macro_block_size=16,
            quality=7,
        )
        self._gen.send(None)
        self.camera = mujoco.MjvCamera()
        # behind the user's left shoulder, looking at the workspace ahead of the chair
        self.camera.distance, self.camera.azimuth, self.camera.elevation = 2.2, -35.0, -25.0
        self.next_t = 0.0
        self.frames = 0

    def maybe_frame(self, t: float) -> None:
        """Render when ``t`` [s] has reached the next frame time."""
        if t + 1e-9 < self.next_t:
            return
        self.next_t += self.period
        Hc = self.sim.state().H_chair
        self.camera.lookat[:] = Hc[:3, :3] @ np.array([0.7, -0.2, 0.9]) + Hc[:3, 3]
        self.camera.azimuth = -35.0 + float(np.degrees(np.arctan2(Hc[1, 0], Hc[0, 0])))
        self.renderer.update_scene(self.sim.data, self.camera)
        self._gen.send(np.ascontiguousarray(self.renderer.render()).tobytes())
        self.frames += 1

    def close(self) -> Path | None:
        """Finish the MP4; returns its path (None without frames)."""
        self.renderer.close()
        self._gen.close()
        if not self.frames:
            self.path.unlink(missing_ok=True)
            return None
        return self.path
