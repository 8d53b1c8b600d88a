"""Agents that turn an operator command into a behavior tree, learning the robot only from its contract."""
