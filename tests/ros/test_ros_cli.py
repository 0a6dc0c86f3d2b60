"""The ``thermscout ros`` commands: one-line errors without ROS, and the rest of thermscout
never importing rospy."""

from __future__ import annotations

import subprocess
import sys
import textwrap

# Hides the ROS 1 Python packages from the interpreter, as on a machine without ROS.
_HIDE_ROS = textwrap.dedent("""
    import importlib.abc, sys
    class HideRos(importlib.abc.MetaPathFinder):
        def find_spec(self, name, path=None, target=None):
            if name.split(".")[0] in ("rospy", "genpy", "rosgraph", "std_msgs", "sensor_msgs"):
                raise ModuleNotFoundError(f"No module named {name!r}")
            return None
    sys.meta_path.insert(0, HideRos())
""")


def _run(code: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-c", _HIDE_ROS + textwrap.dedent(code)],
                          capture_output=True, text=True, timeout=60)


def test_ros_commands_fail_in_one_line_without_ros(tmp_path) -> None:
    for cmd in (["ros", "station", "--out", str(tmp_path / "o")],
                ["ros", "search-module", "synth:victim-rubble"]):
        p = _run(f"import sys\nfrom thermscout.cli import main\nsys.exit(main({cmd!r}))")
        assert p.returncode == 2, p.stderr
        lines = p.stderr.strip().splitlines()
        assert len(lines) == 1 and "ROS 1 Python module 'rospy' is not installed" in lines[0]


def test_rest_of_thermscout_never_imports_rospy() -> None:
    p = _run("""
        import sys
        import thermscout.cli, thermscout.io, thermscout.radiometry, thermscout.ros
        import thermscout.ros.fields, thermscout.ros.motion, thermscout.ros.master
        import thermscout.ros.offline, thermscout.ros.mcap_out  # `thermscout ros bag` needs no ROS
        thermscout.cli.build_parser()
        assert thermscout.ros.missing_ros() is not None
        bad = sorted(m for m in sys.modules if m.split(".")[0] in ("rospy", "genpy", "rosgraph"))
        assert not bad, bad
        print("ok")
    """)
    assert p.returncode == 0 and p.stdout.strip() == "ok", p.stderr


def test_msg_path_points_at_the_generated_package() -> None:
    from pathlib import Path

    p = subprocess.run([sys.executable, "-m", "thermscout.cli", "ros", "msg-path"],
                       capture_output=True, text=True, timeout=60)
    assert p.returncode == 0
    assert (Path(p.stdout.strip()) / "thermscout_msgs" / "msg" / "_Alarm.py").exists()
