"""The ``thermscout_msgs`` message package: Victim, VictimArray, Alarm.

The definitions are the ``.msg`` files in ``thermscout/ros/msg``; their genpy code is shipped in
``thermscout/ros/gen/thermscout_msgs`` (regenerate with ``python -m thermscout.ros.genmsg``; a
test checks the copy is current), so a plain ``pip install`` needs no build step. Importing this
module appends ``gen/`` to ``sys.path``, making the package importable as ``thermscout_msgs``,
the name ROS tools look messages up by. In another interpreter:
``PYTHONPATH=$(thermscout ros msg-path) rostopic echo /thermscout/alarms``.
"""

from __future__ import annotations

import sys

from thermscout.ros.genmsg import GEN_DIR, MSG_DIR, PACKAGE

if str(GEN_DIR) not in sys.path:
    sys.path.append(str(GEN_DIR))

from thermscout_msgs.msg import Alarm, Victim, VictimArray  # noqa: E402

__all__ = ["GEN_DIR", "MSG_DIR", "PACKAGE", "Alarm", "Victim", "VictimArray"]
