# The MCP prompts this robot server offers (data, not code: edit freely). A client lists them with
# prompts/list and fills one with prompts/get; Claude Code offers each as a slash command
# (/mcp__graft__synthesize_bt "TASK"), Claude Desktop in its prompt menu.
#
# In `text`, {name} stands for the argument of that name and is replaced literally (no other
# braces are special).

synthesize_bt:
  title: Synthesize a behavior tree
  description: >-
    Start a behavior-tree synthesis for a task: the instruction the paper gives the coding agent
    (learn the robot from its contract, build a tree the validation gate accepts, send it to the
    robot).
  arguments:
    task: >-
      The task for the robot, in the operator's words, e.g. "pick the bread from the pantry and
      bring it to the kitchen table".
  # The agent's instruction, in the paper's words (Sec. "System Level Prompt & Models").
  text: >-
    Query the robot MCP server for the skill library, BT schema, and rootstocks, (if available),
    then construct a valid BT and send it to the robot. The robot task is to {task}
