"""Odometry -> still/moving, image order bookkeeping, and the frame-rate estimate (no ROS)."""

from __future__ import annotations

import pytest

from thermscout.ros.motion import FrameOrder, OdomMotion, StreamStats

STILL = ((0.0, 0.0, 0.0), (0.0, 0.0, 0.0))


def test_no_odometry_means_unknown() -> None:
    assert OdomMotion().moving(10.0) is None


@pytest.mark.parametrize(
    ("linear", "angular", "moving"),
    [
        ((0.0, 0.0, 0.0), (0.0, 0.0, 0.0), False),
        ((0.01, 0.0, 0.0), (0.0, 0.0, 0.01), False),  # odometry noise
        ((0.3, 0.0, 0.0), (0.0, 0.0, 0.0), True),  # driving
        ((0.0, -0.08, 0.0), (0.0, 0.0, 0.0), True),  # sideways (holonomic base)
        ((0.0, 0.0, 0.0), (0.0, 0.0, -0.2), True),  # turning on the spot
    ],
)
def test_twist_thresholds(linear, angular, moving) -> None:
    m = OdomMotion()
    m.update(1.0, linear, angular)
    assert m.moving(1.05) is moving


def test_stays_moving_while_settling_then_still() -> None:
    m = OdomMotion(settle_s=0.5)
    m.update(1.0, (0.5, 0.0, 0.0), (0.0, 0.0, 0.0))
    m.update(1.1, *STILL)
    assert m.moving(1.2) is True
    m.update(1.6, *STILL)
    assert m.moving(1.65) is False


def test_stale_odometry_falls_back_to_unknown() -> None:
    m = OdomMotion(stale_s=1.0)
    m.update(1.0, *STILL)
    assert m.moving(1.9) is False
    assert m.moving(2.2) is None


def test_images_get_the_motion_of_their_own_moment() -> None:
    m = OdomMotion(settle_s=0.2)
    m.update(1.0, (0.5, 0.0, 0.0), (0.0, 0.0, 0.0))
    m.update(2.0, *STILL)
    m.update(2.5, *STILL)
    m.update(1.5, (0.5, 0.0, 0.0), (0.0, 0.0, 0.0))  # arrived late
    # asked after all of it arrived (a backlog): each image's own time decides
    assert m.moving(1.05) is True and m.moving(1.6) is True
    assert m.moving(2.6) is False
    assert m.moving(0.5) is None  # before the first odometry


def test_in_order_stream_counts_gaps_as_drops() -> None:
    stats = StreamStats()
    order = FrameOrder(stats)
    verdicts = [order.check(seq, seq / 30) for seq in (1, 2, 3, 6, 7, 10)]
    assert verdicts == ["ok"] * 6
    assert stats.dropped == 2 + 2 and stats.out_of_order == 0


def test_out_of_order_is_flagged_and_not_counted_as_drop() -> None:
    stats = StreamStats()
    order = FrameOrder(stats)
    assert order.check(1, 1.0) == "ok"
    assert order.check(3, 1.2) == "ok"
    assert order.check(2, 1.1) == "out-of-order"  # arrived late
    assert order.check(4, 1.2) == "out-of-order"  # same stamp as one processed
    assert order.check(5, 1.3) == "ok"
    assert stats.out_of_order == 2 and stats.dropped == 1  # seq 2, counted when 3 came first


def test_restarted_publisher_is_not_disorder() -> None:
    stats = StreamStats()
    order = FrameOrder(stats)
    for seq in range(1, 200):
        order.check(seq, seq / 30)
    assert order.check(1, 100.0) == "restart"
    assert order.check(2, 100.05) == "ok"
    assert stats.source_restarts == 1 and stats.dropped == 0 and stats.out_of_order == 0


def test_estimate_fps() -> None:
    pytest.importorskip("rospy")
    from thermscout.ros.station import estimate_fps

    assert estimate_fps([i / 9.0 for i in range(8)]) == pytest.approx(9.0)
    # one long gap (a dropped frame) does not move the median
    assert estimate_fps([0, 1 / 30, 2 / 30, 5 / 30, 6 / 30, 7 / 30]) == pytest.approx(30.0)
    assert estimate_fps([1.0]) == 30.0
    assert estimate_fps([1.0, 1.0, 1.0], default=25.0) == 25.0
