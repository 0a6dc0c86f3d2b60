"""Finding and starting a ROS master: real rosmaster processes on free ports."""

from __future__ import annotations

import pytest

from thermscout.ros import missing_ros
from thermscout.ros.errors import MasterError
from thermscout.ros.master import Master, ensure_master, free_port, master_pid, master_uri

pytestmark = pytest.mark.skipif(
    missing_ros(need_master=True) is not None, reason=str(missing_ros(need_master=True)))


def test_nothing_answers_on_a_free_port() -> None:
    assert master_pid(master_uri(free_port()), timeout_s=0.5) is None


def test_start_answer_stop(tmp_path) -> None:
    with Master(ros_home=tmp_path) as m:
        assert master_pid(m.uri) == m.pid
        with pytest.raises(MasterError, match="already answers"):
            Master(m.port).start()
        assert ensure_master(m.uri, start=False) is None  # one answers: nothing to do
    assert master_pid(m.uri, timeout_s=0.5) is None
    assert (tmp_path / "log" / f"rosmaster-{m.port}.log").exists()


def test_ensure_master_without_permission_to_start() -> None:
    uri = master_uri(free_port())
    with pytest.raises(MasterError, match="pass --start-master"):
        ensure_master(uri, start=False)


def test_ensure_master_starts_one_when_asked(tmp_path) -> None:
    uri = master_uri(free_port())
    m = ensure_master(uri, start=True, ros_home=tmp_path)
    try:
        assert m is not None and master_pid(uri) == m.pid
    finally:
        m.stop()


def test_cannot_start_a_master_on_another_machine() -> None:
    with pytest.raises(MasterError, match="only start a master on this machine"):
        ensure_master("http://192.0.2.1:11311", start=True)


def test_a_hosted_master_that_dies_is_started_again(tmp_path, ros_master) -> None:
    import os
    import signal
    import time

    from thermscout.ros.node import MasterWatch

    hosted = Master(ros_home=tmp_path).start()
    watch = MasterWatch(hosted.uri, period_s=0.1, hosted=hosted).start()
    try:
        first = hosted.pid
        os.kill(first, signal.SIGKILL)
        deadline = time.monotonic() + 20
        while watch.restarts == 0:
            assert time.monotonic() < deadline, "the master was not restarted"
            time.sleep(0.05)
        assert hosted.pid != first and master_pid(hosted.uri) == hosted.pid
    finally:
        watch.stop()
        hosted.stop()
