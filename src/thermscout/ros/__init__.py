"""ROS 1 shell of thermscout: the robot's search module and the processing station (paper 000 §II-A).

This is the only package that imports ``rospy``. Importing ``thermscout.ros`` itself does not;
the submodules that talk to ROS do. :func:`require_ros` turns a missing ROS installation into one
:class:`RosUnavailableError` line.
"""

from __future__ import annotations

import importlib.util
import shutil

from thermscout.ros.errors import (
    ImageMessageError,
    MasterError,
    RosError,
    RosUnavailableError,
)

__all__ = [
    "ImageMessageError",
    "MasterError",
    "RosError",
    "RosUnavailableError",
    "missing_ros",
    "require_ros",
]

_NEEDED_MODULES = ("rospy", "genpy", "std_msgs", "sensor_msgs", "nav_msgs", "visualization_msgs")


def missing_ros(*, need_master: bool = False) -> str | None:
    """Why ROS 1 cannot be used here, or None when it can."""
    for name in _NEEDED_MODULES:
        try:
            found = importlib.util.find_spec(name) is not None
        except (ImportError, ValueError):
            found = False
        if not found:
            return (
                f"ROS 1 Python module {name!r} is not installed (Debian: apt-get install ros-core "
                "python3-rospy python3-sensor-msgs python3-nav-msgs python3-visualization-msgs)"
            )
    if need_master and shutil.which("rosmaster") is None:
        return "rosmaster is not on PATH (Debian: apt-get install ros-core)"
    return None


def require_ros(*, need_master: bool = False) -> None:
    """Raise :class:`RosUnavailableError` when ROS 1 is missing."""
    reason = missing_ros(need_master=need_master)
    if reason is not None:
        raise RosUnavailableError(reason)
