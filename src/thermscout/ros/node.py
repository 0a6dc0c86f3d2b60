"""One rospy node per process, and keeping its registrations alive across master restarts.

rospy registers a node's topics with the master once; a master that restarts forgets them and
rospy never tells it again, so new peers cannot find us. :class:`MasterWatch` notices the
master's pid change and registers every publisher and subscriber of this process again.
"""

from __future__ import annotations

import logging
import threading
from pathlib import Path


def _quiet_rospy() -> None:
    """Keep rospy's chatter (it logs each registration at INFO) out of thermscout's stderr."""
    if not logging.getLogger("thermscout").isEnabledFor(logging.DEBUG):
        for name in ("rospy", "rosout", "rosgraph"):
            logging.getLogger(name).setLevel(logging.WARNING)


_quiet_rospy()  # before importing rospy, which logs on import

import rospy  # noqa: E402
from rospy.impl.registration import (  # noqa: E402
    RegManager,
    Registration,
    get_registration_listeners,
    get_topic_manager,
)

from thermscout.ros.errors import MasterError  # noqa: E402
from thermscout.ros.master import Master, configure_env, master_pid, wait_for_master  # noqa: E402

log = logging.getLogger(__name__)


def init_node(name: str, *, uri: str | None = None, ros_home: str | Path | None = None,
              wait_s: float = 10.0) -> str:
    """Initialise this process's rospy node ``name`` (once; later calls return the first name).

    Waits up to ``wait_s`` for the master. rospy's own signal handlers are off: callers handle
    SIGINT/SIGTERM so they can finish their work before leaving.
    """
    if rospy.core.is_initialized():
        return rospy.get_name()
    uri = configure_env(uri, ros_home=ros_home)
    wait_for_master(uri, timeout_s=wait_s)
    root = logging.getLogger()
    handlers, level = list(root.handlers), root.level
    _quiet_rospy()
    rospy.init_node(name, anonymous=False, disable_signals=True)
    # rospy's logging config replaces the root handlers with its log file: keep ours as well
    for h in handlers:
        if h not in root.handlers:
            root.addHandler(h)
    root.setLevel(level)
    log.debug("rospy node %s on master %s", rospy.get_name(), uri)
    return rospy.get_name()


def shutdown_node(reason: str = "done") -> None:
    if rospy.core.is_initialized() and not rospy.is_shutdown():
        rospy.signal_shutdown(reason)


def reregister() -> int:
    """Register all of this process's publishers and subscribers with the master again.

    Returns how many topics were registered. Subscribers get the master's current publisher
    list, so they connect to publishers that registered with the new master before us.
    """
    managers = [m for m in get_registration_listeners().listeners if isinstance(m, RegManager)]
    if not managers:
        return 0
    tm = get_topic_manager()
    pubs, subs = tm.get_publications(), tm.get_subscriptions()
    for reg in managers:
        for name, type_name in pubs:
            reg.reg_added(name, type_name, Registration.PUB)
        for name, type_name in subs:
            reg.reg_added(name, type_name, Registration.SUB)
    return len(pubs) + len(subs)


class MasterWatch:
    """A daemon thread that re-registers this node when the master comes back as a new process.

    With ``hosted`` (the master this process started) a master that died is started again on
    the same port, as the processing station hosts the master in paper 000 §II-A.
    """

    def __init__(self, uri: str, *, period_s: float = 0.5, hosted: Master | None = None) -> None:
        self.uri = uri
        self.period_s = period_s
        self.hosted = hosted
        self.restarts = 0
        self.connected = True
        self._pid = master_pid(uri)
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, name="thermscout-master-watch",
                                        daemon=True)

    def start(self) -> MasterWatch:
        self._thread.start()
        return self

    def stop(self) -> None:
        self._stop.set()
        if self._thread.is_alive():
            self._thread.join(timeout=5.0)

    def _run(self) -> None:
        while not self._stop.wait(self.period_s):
            pid = master_pid(self.uri, timeout_s=min(1.0, self.period_s * 2))
            if pid is None:
                if self.connected:
                    log.warning("ROS master at %s does not answer; waiting for it", self.uri)
                self.connected = False
                if self.hosted is not None and not self.hosted.running:
                    self._restart_hosted()
                continue
            if pid != self._pid:
                self._pid = pid
                n = reregister()
                self.restarts += 1
                log.warning("ROS master at %s restarted (pid %d): re-registered %d topics",
                            self.uri, pid, n)
            self.connected = True

    def _restart_hosted(self) -> None:
        assert self.hosted is not None
        try:
            self.hosted.start()
        except MasterError as err:
            log.warning("cannot restart the ROS master: %s", err)
