"""The robot-side MCP server (``graft serve``): contract tools, the validation gate, the runtime.

``create_server`` builds the server (tests connect the SDK's in-memory client to it);
``robot.server.transports`` runs it over stdio or streamable HTTP with a bearer token.
"""

from robot.server.app import create_server
from robot.server.state import ServerSettings, ServerState

__all__ = ["ServerSettings", "ServerState", "create_server"]
