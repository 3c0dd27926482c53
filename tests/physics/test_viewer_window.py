"""Stage physics: `avdtc view` opens a real MuJoCo window on an X display (Xvfb + Mesa here).

Skipped where no Xvfb is installed (CI installs it: .ci/run). The viewer is a separate process:
the test waits for its window to be mapped, checks that it drew the scene, then closes it.
"""

import os
import shutil
import signal
import subprocess
import sys
import time

import pytest

pytestmark = pytest.mark.skipif(shutil.which("Xvfb") is None, reason="Xvfb is not installed")

SCENE = "scene viewer_check seed 1\n\ntable\nbowl on table\napple x2 in bowl\nchair left_of table\n"


@pytest.fixture
def display():
    read, write = os.pipe()
    server = subprocess.Popen(
        ["Xvfb", "-displayfd", str(write), "-screen", "0", "1280x800x24", "-nolisten", "tcp"],
        pass_fds=(write,),
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    os.close(write)
    with os.fdopen(read) as f:
        number = f.readline().strip()  # Xvfb writes the display number once it accepts clients
    assert number.isdigit(), "Xvfb did not start"
    yield f":{number}"
    server.terminate()
    server.wait(timeout=10)


def windows(display: str) -> str:
    if shutil.which("xwininfo") is None:
        return ""
    return subprocess.run(
        ["xwininfo", "-root", "-tree"], env={**os.environ, "DISPLAY": display}, capture_output=True, text=True
    ).stdout


def test_view_opens_a_window_that_draws_the_scene(display, tmp_path):
    from PIL import ImageGrab

    path = tmp_path / "room.scene"
    path.write_text(SCENE, encoding="utf-8")
    env = {**os.environ, "DISPLAY": display}
    env.pop("MUJOCO_GL", None)  # the viewer chooses GLFW itself
    viewer = subprocess.Popen(
        [sys.executable, "-m", "avdt_compiler", "view", str(path)],
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        deadline, shot = time.monotonic() + 120, None
        while time.monotonic() < deadline and viewer.poll() is None:
            time.sleep(1.0)
            shot = ImageGrab.grab(xdisplay=display)
            if len(shot.getcolors(1 << 24) or ()) > 50:  # the viewer's panels and the scene (blank: 1)
                time.sleep(2.0)  # a few frames more
                shot = ImageGrab.grab(xdisplay=display)
                break
        assert viewer.poll() is None, f"the viewer exited: {viewer.communicate()[1]}"
        colours = shot.getcolors(1 << 24)
        assert colours is not None and len(colours) > 50, "nothing was drawn on the display"
        tree = windows(display)
        if tree:
            assert '"MuJoCo : viewer_check"' in tree
    finally:
        viewer.send_signal(signal.SIGTERM)
        try:
            viewer.wait(timeout=20)
        except subprocess.TimeoutExpired:
            viewer.kill()
            viewer.wait()
