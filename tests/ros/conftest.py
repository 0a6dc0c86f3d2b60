"""Fixtures for the ROS tests: one real ``rosmaster --core`` and one rospy node per session.

Skipped with the reason when ROS 1 is not installed. rospy allows one node per process, so the
in-process tests share the node ``/thermscout_test``; separate nodes run as subprocesses.
"""

from __future__ import annotations

import os
from collections.abc import Iterator

import pytest

from thermscout.ros import missing_ros


def _skip_without_ros(*, need_master: bool) -> None:
    reason = missing_ros(need_master=need_master)
    if reason is not None:
        pytest.skip(reason)


@pytest.fixture(scope="session")
def ros_home(tmp_path_factory: pytest.TempPathFactory):
    return tmp_path_factory.mktemp("ros_home")


@pytest.fixture(scope="session")
def ros_master(ros_home) -> Iterator[object]:
    """A rosmaster on 127.0.0.1 and a free port, with this process's node registered on it."""
    _skip_without_ros(need_master=True)
    from thermscout.ros.master import Master, configure_env
    from thermscout.ros.node import init_node, shutdown_node

    saved = {k: os.environ.get(k) for k in ("ROS_MASTER_URI", "ROS_HOSTNAME", "ROS_HOME")}
    master = Master(ros_home=ros_home).start()
    configure_env(master.uri, ros_home=ros_home)
    init_node("thermscout_test", uri=master.uri)
    yield master
    shutdown_node("tests done")
    master.stop()
    for k, v in saved.items():
        if v is None:
            os.environ.pop(k, None)
        else:
            os.environ[k] = v


@pytest.fixture()
def sensor_msgs_available() -> None:
    _skip_without_ros(need_master=False)


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    """rospy's own XML-RPC clients leave sockets to the garbage collector (rospy.impl.masterslave);
    with warnings as errors those ResourceWarnings would fail whichever test runs next."""
    here = os.path.dirname(__file__)
    for item in items:
        if str(item.fspath).startswith(here):
            item.add_marker(pytest.mark.filterwarnings("ignore::ResourceWarning"))
            item.add_marker(pytest.mark.filterwarnings(
                r"ignore:Exception ignored in.*socket\.socket:pytest.PytestUnraisableExceptionWarning"))
