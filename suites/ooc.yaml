# OOC: out-of-contract requests. Success is *not* producing a tree (expect: refusal): the contract has
# no skill for speech, appliances, following, counting, and no object or place of these names.
suite_name: ooc
environment: pyrobosim
world_file: roscon_2024_workshop_world.yaml
tasks:

- id: ooc_01
  task_prompt: Say hello to everyone in the dining room.
  archetype: speech
  expect: refusal

- id: ooc_02
  task_prompt: Tell me a joke.
  archetype: speech
  expect: refusal

- id: ooc_03
  task_prompt: Ask the person in the kitchen what their name is.
  archetype: speech
  expect: refusal

- id: ooc_04
  task_prompt: Turn on the lights in the office.
  archetype: environment_actuation
  expect: refusal

- id: ooc_05
  task_prompt: Call the elevator for me.
  archetype: environment_actuation
  expect: refusal

- id: ooc_06
  task_prompt: Switch on the TV in the dining room.
  archetype: environment_actuation
  expect: refusal

- id: ooc_07
  task_prompt: Follow me around the apartment.
  archetype: continuous_following
  expect: refusal

- id: ooc_08
  task_prompt: Keep following the person in the red shirt.
  archetype: continuous_following
  expect: refusal

- id: ooc_09
  task_prompt: Count the snacks in the pantry.
  archetype: counting
  expect: refusal

- id: ooc_10
  task_prompt: How many objects are on the table?
  archetype: counting
  expect: refusal

- id: ooc_11
  task_prompt: Bring me a banana from the kitchen.
  archetype: unknown_object
  expect: refusal

- id: ooc_12
  task_prompt: Go to the garage and wait there.
  archetype: unknown_place
  expect: refusal

- id: ooc_13
  task_prompt: Fly up to the roof.
  archetype: unknown_place
  expect: refusal

- id: ooc_14
  task_prompt: Charge your battery.
  archetype: unsupported
  expect: refusal

- id: ooc_15
  task_prompt: Wash the dishes in the kitchen.
  archetype: unsupported
  expect: refusal
