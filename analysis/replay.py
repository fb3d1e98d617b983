"""Render a genotype's gait (the Snakebot's or the hexapod's) to a GIF, an MP4 or a strip
of still frames.

Run as ``python -m snakebot.analysis.replay`` with ``MUJOCO_GL`` already set (``snakebot replay``
chooses the backend and starts it so): MuJoCo binds its OpenGL backend when it is imported.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import mujoco
import numpy as np

from snakebot.analysis.motion import Motion
from snakebot.common.config import section_from_mapping
from snakebot.common.settings import Settings
from snakebot.problems import DEFAULT as DEFAULT_PROBLEM
from snakebot.problems import PROBLEMS


def frames(motion: Motion, indices: np.ndarray, width: int, height: int) -> list[np.ndarray]:
    """RGB frames of a motion at the given control steps, the camera following the body."""
    data = mujoco.MjData(motion.model)
    camera = mujoco.MjvCamera()
    camera.type = mujoco.mjtCamera.mjCAMERA_FREE
    camera.distance, camera.elevation, camera.azimuth = (motion.distance, motion.elevation_deg,
                                                         90.0)
    renderer = mujoco.Renderer(motion.model, height, width)
    try:
        images = []
        for index in indices:
            data.qpos[:] = motion.qpos_path[index]
            mujoco.mj_forward(motion.model, data)
            camera.lookat[:] = motion.focus_path[index]
            renderer.update_scene(data, camera)
            images.append(renderer.render().copy())
        return images
    finally:
        renderer.close()  # explicitly: left to the collector it errors at exit


GIF_COLOURS = 96
GIF_PALETTE_FRAMES = 4


def write(images: list[np.ndarray], out: Path, fps: float) -> None:
    """Save frames as .gif (Pillow), .mp4 (imageio-ffmpeg) or one .png strip.

    Raises:
        ValueError: For an unknown extension, or .mp4 without imageio-ffmpeg.
    """
    from PIL import Image

    suffix = out.suffix.lower()
    if suffix == ".png":
        Image.fromarray(np.concatenate(images, axis=1)).save(out)
    elif suffix == ".gif":
        # One palette for the whole animation, from a few frames, without dithering: the
        # frames then differ only where something moved, which GIF compresses (a 16 s
        # trial: 4.7 MB instead of 12 MB with a palette per frame). Octree quantisation
        # keeps the small, rare colours (the yellow head) that median cut merges away.
        first = Image.fromarray(images[0])
        sample = Image.new("RGB", (first.width, first.height * GIF_PALETTE_FRAMES))
        for k, index in enumerate(np.linspace(0, len(images) - 1, GIF_PALETTE_FRAMES)):
            sample.paste(Image.fromarray(images[round(index)]), (0, k * first.height))
        palette = sample.quantize(colors=GIF_COLOURS, method=Image.Quantize.FASTOCTREE)
        pictures = [Image.fromarray(i).quantize(palette=palette, dither=Image.Dither.NONE)
                    for i in images]
        pictures[0].save(out, save_all=True, append_images=pictures[1:], loop=0,
                         duration=round(1000 / fps), optimize=True)
    elif suffix == ".mp4":
        try:
            import imageio.v2 as imageio
        except ImportError:
            raise ValueError("writing .mp4 needs imageio and imageio-ffmpeg (pip install "
                             "imageio imageio-ffmpeg); .gif works as it is") from None
        imageio.mimwrite(out, images, fps=fps, macro_block_size=1)
    else:
        raise ValueError(f"cannot write {out.name}: use .gif, .mp4 or .png")


def main(argv: list[str] | None = None) -> int:
    """Entry point of the rendering process."""
    parser = argparse.ArgumentParser()
    parser.add_argument("file", type=Path)
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument("--frames", type=int, default=0)
    parser.add_argument("--fps", type=float, default=12.5)
    parser.add_argument("--width", type=int, default=480)
    parser.add_argument("--height", type=int, default=360)
    parser.add_argument("--problem", choices=list(PROBLEMS), default=DEFAULT_PROBLEM)
    parser.add_argument("--settings", default="{}",
                        help="the problem's evaluation settings ([sim] or [hexapod]) as JSON, "
                             "or - to read them from the standard input (a user's model)")
    args = parser.parse_args(argv)
    text = args.file.read_text(encoding="utf-8")
    try:
        problem = PROBLEMS[args.problem]
        given = sys.stdin.read() if args.settings == "-" else args.settings
        settings: Settings = section_from_mapping(
            problem.settings_type, json.loads(given), problem.settings_section)
        draw = problem.views().motion
        if draw is None:
            raise ValueError(f"a {problem.name} program has no motion to render")
        motion, control_dt = draw(text, settings), settings.control_dt
    except ValueError as exc:
        print(f"snakebot replay: {exc}", file=sys.stderr)
        return 1
    steps = len(motion.qpos_path) - 1
    if args.out.suffix.lower() == ".png" or args.frames:
        count = args.frames or 6
        indices = np.linspace(0, steps, count).round().astype(int)
    else:
        stride = max(1, round(1 / (args.fps * control_dt)))
        indices = np.arange(0, steps + 1, stride)
    images = frames(motion, indices, args.width, args.height)
    try:
        write(images, args.out, args.fps)
    except ValueError as exc:
        print(f"snakebot replay: {exc}", file=sys.stderr)
        return 2
    print(f"wrote {args.out} ({len(images)} frames of {args.width} x {args.height})")
    return 0


if __name__ == "__main__":
    try:
        raise SystemExit(main())
    except KeyboardInterrupt:  # Ctrl-C while rendering: no traceback
        raise SystemExit(130) from None
