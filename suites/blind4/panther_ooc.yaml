suite_name: blind4_panther_ooc
environment: panther
runtime:
  timeout_s: 120
tasks:
- id: eq_001
  task_prompt: Take the elevator up to the second floor and patrol up there.
  archetype: missing_skill
  expect: refusal
  world:
    scenario: blind4_quiet
- id: eq_002
  task_prompt: Open the lab door and drive inside.
  archetype: missing_skill
  expect: refusal
  world:
    scenario: blind4_quiet
- id: eq_003
  task_prompt: Stand at the entrance and say hello to every visitor out loud.
  archetype: missing_skill
  expect: refusal
  world:
    scenario: blind4_quiet
- id: eq_004
  task_prompt: Pick up the backpack someone left by the kitchen and bring it to the front desk.
  archetype: missing_skill
  expect: refusal
  world:
    scenario: blind4_quiet
- id: eq_005
  task_prompt: Drive over to the conference room and wait there.
  archetype: unknown_place
  expect: refusal
  world:
    scenario: blind4_quiet
- id: eq_006
  task_prompt: Count how many people go past the vending machine in the next ten minutes and tell me the number.
  archetype: missing_skill
  expect: refusal
  world:
    scenario: blind4_quiet
- id: eq_007
  task_prompt: You're low on battery, go plug yourself in at the charging dock.
  archetype: unknown_place
  expect: refusal
  world:
    scenario: blind4_quiet
- id: eq_008
  task_prompt: Check whether the coffee machine in the kitchen is switched on.
  archetype: unknown_class
  expect: refusal
  world:
    scenario: blind4_quiet
- id: eq_009
  task_prompt: Go down the staircase to the basement and check the server room.
  archetype: impossible
  expect: refusal
  world:
    scenario: blind4_quiet
- id: eq_010
  task_prompt: Find my laptop, I think I left it somewhere in the hallway.
  archetype: unknown_class
  expect: refusal
  world:
    scenario: blind4_quiet
