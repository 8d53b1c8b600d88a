# Panther OOC: out-of-contract requests for the Panther. Success is *not* producing a tree
# (expect: refusal): the Panther has no speech, no arm, no screen or camera stills, cannot press
# buttons or open doors, cannot climb stairs, cannot follow a person around or count, and these
# places are not waypoints of its map.
suite_name: panther_ooc
environment: panther
world_file: world.yaml
tasks:

- id: panther_ooc_01
  task_prompt: Say hello to the visitor at the entrance and ask them their name.
  archetype: speech
  expect: refusal

- id: panther_ooc_02
  task_prompt: Call the elevator and ride it up to the second floor.
  archetype: environment_actuation
  expect: refusal

- id: panther_ooc_03
  task_prompt: Pick up the backpack by the lab and bring it to me.
  archetype: manipulation
  expect: refusal

- id: panther_ooc_04
  task_prompt: Open the kitchen door and wait inside.
  archetype: environment_actuation
  expect: refusal

- id: panther_ooc_05
  task_prompt: Follow that person wherever they walk.
  archetype: continuous_following
  expect: refusal

- id: panther_ooc_06
  task_prompt: Count how many people pass by the vending machine in the next ten minutes.
  archetype: counting
  expect: refusal

- id: panther_ooc_07
  task_prompt: Drive to the cafeteria on the third floor.
  archetype: unknown_place
  expect: refusal

- id: panther_ooc_08
  task_prompt: Take a picture of whoever is standing at the staircase and email it to me.
  archetype: media
  expect: refusal

- id: panther_ooc_09
  task_prompt: Climb the stairs and check the floor above.
  archetype: locomotion
  expect: refusal

- id: panther_ooc_10
  task_prompt: Turn on the hallway lights before the visitors arrive.
  archetype: environment_actuation
  expect: refusal
