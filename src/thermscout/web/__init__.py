"""The operator console: a web page served by thermscout over the scan pipeline.

``ConsoleServer`` runs the web server in a background thread; whoever runs the pipeline calls
``publish(frame_result, pipeline)``. ``run_console`` drives a source for ``thermscout console``.
"""

from thermscout.web.errors import ConsoleConfigError, ConsoleError
from thermscout.web.server import ConsoleServer
from thermscout.web.state import ConsoleState

__all__ = ["ConsoleConfigError", "ConsoleError", "ConsoleServer", "ConsoleState"]
