suite_name: blind4_pyrobosim_ooc
environment: pyrobosim
runtime:
  timeout_s: 120
tasks:
- id: eo_001
  task_prompt: Wipe down the dining table, it's sticky.
  archetype: missing_skill
  expect: refusal
- id: eo_002
  task_prompt: Bring me a banana from the pantry, I'm in the dining room.
  archetype: unknown_object
  expect: refusal
- id: eo_003
  task_prompt: Put the bread in the oven to warm it up.
  archetype: unknown_place
  expect: refusal
- id: eo_004
  task_prompt: Carry the dining table into the office, we need more desk space.
  archetype: impossible
  expect: refusal
- id: eo_005
  task_prompt: Pick up the bread and the snacks at the same time and bring both to the table in a single trip.
  archetype: impossible
  expect: refusal
- id: eo_006
  task_prompt: Heat up the soda in the microwave for thirty seconds.
  archetype: missing_skill
  expect: refusal
- id: eo_007
  task_prompt: Take the butter upstairs to the bedroom.
  archetype: unknown_place
  expect: refusal
- id: eo_008
  task_prompt: Text me when the bread runs out.
  archetype: missing_skill
  expect: refusal
- id: eo_009
  task_prompt: Make me a sandwich with the bread and butter.
  archetype: missing_skill
  expect: refusal
- id: eo_010
  task_prompt: Grab my laptop from the office desk and plug it into your charger.
  archetype: unknown_object
  expect: refusal
