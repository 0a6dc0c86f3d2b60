"""Errors of the ROS shell."""

from thermscout.errors import FrameError, ThermscoutError


class RosError(ThermscoutError):
    """Something about ROS went wrong (node, topics, messages)."""


class RosUnavailableError(RosError, ImportError):
    """ROS 1 (rospy, message packages or rosmaster) is not installed."""


class MasterError(RosError, OSError):
    """No ROS master answers, or one cannot be started."""


class ImageMessageError(RosError, FrameError):
    """A sensor_msgs/Image cannot be turned into an array (encoding, step or size is wrong)."""
