"""``snakebot replay``: real offscreen frames where a backend exists, advice where none does."""

from __future__ import annotations

import os
import subprocess
import sys

import numpy as np
import pytest
from PIL import Image

from snakebot.analysis.render import RenderingUnavailable, usable_backend
from tests.conftest import EXAMPLES

SIDEWINDER = str(EXAMPLES / "sidewinder.xml")


def replay(*args: str, env: dict | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "snakebot", "replay", SIDEWINDER, *args],
                          capture_output=True, text=True, timeout=300, env=env)


@pytest.fixture(scope="module")
def backend() -> str:
    try:
        return usable_backend()
    except RenderingUnavailable as exc:
        pytest.skip(str(exc))


def test_still_frames_make_a_strip_of_the_right_size(backend, tmp_path):
    out = tmp_path / "strip.png"
    proc = replay("--out", str(out), "--frames", "3", "--width", "160", "--height", "120",
                  "--set", "sim.duration=2.0")
    assert proc.returncode == 0, proc.stderr
    with Image.open(out) as image:
        assert image.size == (3 * 160, 120)
        pixels = image.convert("L").getextrema()
        assert pixels[1] - pixels[0] > 30  # a real picture, not a blank frame


def test_gif_has_one_frame_per_sampled_step(backend, tmp_path):
    out = tmp_path / "gait.gif"
    proc = replay("--out", str(out), "--fps", "5", "--width", "96", "--height", "72",
                  "--set", "sim.duration=2.0")
    assert proc.returncode == 0, proc.stderr
    with Image.open(out) as image:
        assert image.size == (96, 72) and image.n_frames == 11  # 2 s at 5 fps, both ends


def test_bad_output_names_and_files_are_refused(tmp_path):
    proc = replay("--out", str(tmp_path / "gait.avi"))
    assert proc.returncode == 2 and ".gif, .mp4 or .png" in proc.stderr
    bad = tmp_path / "bad.xml"
    bad.write_text("<genotype/>")
    proc = subprocess.run([sys.executable, "-m", "snakebot", "replay", str(bad), "--out",
                           str(tmp_path / "x.gif")], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2 and "Traceback" not in proc.stderr


def test_without_a_backend_it_says_what_to_install(tmp_path):
    env = {**os.environ, "MUJOCO_GL": "osmesa", "PYOPENGL_PLATFORM": "osmesa"}
    proc = replay("--out", str(tmp_path / "s.png"), "--frames", "1", "--width", "32",
                  "--height", "24", "--set", "sim.duration=0.4", env=env)
    if proc.returncode == 0:  # OSMesa is installed here: then it must have rendered
        assert (tmp_path / "s.png").stat().st_size > 0
    else:
        assert proc.returncode == 3
        assert "apt-get install" in proc.stderr and "MUJOCO_GL" in proc.stderr


def test_an_invalid_mujoco_gl_is_named_as_such_and_ignored_where_nothing_renders(tmp_path):
    env = {**os.environ, "MUJOCO_GL": "bogus"}
    proc = replay("--out", str(tmp_path / "s.png"), "--frames", "1", env=env)
    assert proc.returncode == 2 and "invalid value MUJOCO_GL='bogus'" in proc.stderr
    assert "apt-get" not in proc.stderr
    evaluated = subprocess.run([sys.executable, "-m", "snakebot", "evaluate",
                                str(EXAMPLES / "sidewinder.xml"), "--set", "sim.duration=0.4"],
                               capture_output=True, text=True, timeout=120, env=env)
    assert evaluated.returncode == 0 and evaluated.stdout.splitlines()[0].endswith(": ok")


def test_a_gif_shares_one_palette_and_keeps_a_small_rare_colour(tmp_path):
    import numpy as np

    from snakebot.analysis.replay import write

    rng = np.random.default_rng(0)
    frames = []
    for step in range(8):
        frame = np.zeros((60, 80, 3), dtype=np.uint8)
        frame[..., 2] = 120 + (np.indices((60, 80)).sum(axis=0) % 8) * 10  # a checkered floor
        frame[20:24, 10 + step:14 + step] = (218, 209, 170)  # a small yellow head, moving
        frame += rng.integers(0, 2, frame.shape, dtype=np.uint8)
        frames.append(frame)
    out = tmp_path / "a.gif"
    write(frames, out, fps=10.0)
    gif = Image.open(out)
    assert gif.n_frames == 8
    gif.seek(3)
    red, green, blue = gif.convert("RGB").getpixel((14, 21))
    assert abs(red - 218) < 12 and abs(green - 209) < 12 and abs(blue - 170) < 12


def test_a_disable_inherited_from_a_command_that_does_not_render_counts_as_unset(tmp_path):
    env = {**os.environ, "MUJOCO_GL": "disable"}
    proc = replay("--out", str(tmp_path / "s.png"), "--frames", "1", "--width", "32",
                  "--height", "24", "--set", "sim.duration=0.4", env=env)
    assert "invalid value" not in proc.stderr
    if proc.returncode == 0:  # a backend was found, as with MUJOCO_GL unset
        assert (tmp_path / "s.png").stat().st_size > 0
    else:
        assert proc.returncode == 3 and "apt-get install" in proc.stderr


def test_commands_that_do_not_render_bind_no_opengl_backend():
    probe = ("import os, sys; from snakebot.entry import main; "
             "code = main(['evaluate', sys.argv[1], '--set', 'sim.duration=0.4']); "
             "import mujoco.rendering.classic.gl_context as gl; "
             "print(os.environ['MUJOCO_GL'], 'glfw' in sys.modules, hasattr(gl, 'GLContext'))")
    proc = subprocess.run([sys.executable, "-c", probe, str(EXAMPLES / "sidewinder.xml")],
                          capture_output=True, text=True, timeout=120,
                          env={**os.environ, "MUJOCO_GL": "egl"})
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.splitlines()[-1] == "disable False False"


def head_pixels(strip: Image.Image) -> int:
    """Pixels of the head's yellow (rgba .95 .75 .2) in an image."""
    red, green, blue = np.moveaxis(np.asarray(strip.convert("RGB"), dtype=int), -1, 0)
    return int(((red > 150) & (green > 100) & (green < 210) & (blue < 90)).sum())


def test_the_robot_shows_between_the_corridor_walls(backend, tmp_path):
    out = tmp_path / "corridor.png"
    proc = replay("--out", str(out), "--frames", "1", "--width", "320", "--height", "240",
                  "--set", "sim.duration=1.0", "--set", "sim.env='corridor'")
    assert proc.returncode == 0, proc.stderr
    with Image.open(out) as image:
        assert head_pixels(image) > 20  # the walls, taller than the robot, hide it from 45°


def test_ground_traces_are_drawn_without_a_renderer_and_refused_as_a_gif(tmp_path):
    out = tmp_path / "traces.png"
    proc = replay("--traces", "--out", str(out), "--set", "sim.duration=2.0",
                  env={**os.environ, "MUJOCO_GL": "disable"})
    assert proc.returncode == 0, proc.stderr
    with Image.open(out) as image:
        pixels = np.asarray(image.convert("L"))
        assert image.size[0] > 300 and pixels.min() < 100 < 200 < pixels.max()
    proc = replay("--traces", "--out", str(tmp_path / "traces.gif"))
    assert proc.returncode == 2 and "writes a .png" in proc.stderr


def test_a_sidewinder_rests_on_its_tracks_and_a_roller_does_not():
    import dataclasses

    from snakebot.analysis.gait import record_gait
    from snakebot.analysis.plots import resting_contacts
    from snakebot.common.genotype import parse
    from snakebot.common.sim_config import SimConfig
    sim = dataclasses.replace(SimConfig(), duration=4.0)
    shares = {}
    for name in ("sidewinder", "coil"):
        gait = record_gait(parse((EXAMPLES / f"{name}.xml").read_text()), sim)
        shares[name] = resting_contacts(gait, sim.control_dt).sum() / gait.contacts.sum()
    assert shares["sidewinder"] > 0.3 > shares["coil"], shares
