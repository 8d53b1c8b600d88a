"""The operator side: console, agent loop and synthesizers. Reaches the robot only over MCP."""
