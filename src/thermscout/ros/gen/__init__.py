"""Generated ROS message packages (see thermscout.ros.genmsg)."""
