"""Every algorithm's Processing dialog opens as a person sees it (under Xvfb) and is saved as a picture."""

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize("locale", ["en", "fi"])
def test_every_dialog_opens_under_xvfb(tmp_path, locale):
    xvfb = shutil.which("xvfb-run")
    if not xvfb:
        pytest.skip("xvfb-run (Debian xvfb) is not installed")
    env = {k: v for k, v in os.environ.items() if not k.startswith("PYTHON") and k != "QT_QPA_PLATFORM"}
    env["PATH"] = f"{Path(sys.executable).parent}:/usr/bin:/bin"
    env.setdefault("XDG_RUNTIME_DIR", str(tmp_path))
    proc = subprocess.run(
        [xvfb, "-a", "-s", "-screen 0 1600x1200x24", sys.executable, str(ROOT / "scripts" / "screenshots.py"),
         "--out", str(tmp_path), "--locale", locale],
        env=env, capture_output=True, text=True, timeout=600, cwd=ROOT,
    )
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    from terrain_mobility.algorithms import ALGORITHMS

    suffix = "" if locale == "en" else "_fi"
    for cls in ALGORITHMS:
        png = tmp_path / f"dialog_{cls.ALG_ID}{suffix}.png"
        assert png.exists(), f"{cls.ALG_ID}: no screenshot\n{proc.stdout}\n{proc.stderr[-2000:]}"
        assert 10 * 1024 < png.stat().st_size < 200 * 1024, png.name  # a real dialog, not a blank window
    assert "clipped labels" not in proc.stdout, proc.stdout
