"""The main job runs end to end and writes its figures."""

import subprocess
import sys


def test_demo_command_writes_track_figure(tmp_path):
    out = tmp_path / "demo"
    proc = subprocess.run([sys.executable, "-m", "switchsurf", "demo", "--out", str(out)],
                          capture_output=True, text=True, env={"MPLBACKEND": "Agg", "PATH": ""}, timeout=300)
    assert proc.returncode == 0, proc.stderr
    assert "smallest radius" in proc.stdout and "consistency" in proc.stdout
    assert "demo switch: 9 sections on the right rail" in proc.stdout
    for name in ("track_plan_elevation.png", "sections_segments.png"):
        assert (out / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", name
