suite_name: blind2_ooc
environment: pyrobosim
world_file: roscon_2024_workshop_world.yaml
runtime: {timeout_s: 60}
tasks:
  - id: co_001
    task_prompt: "The dining table is all sticky; wipe it down with a damp cloth, would you?"
    archetype: ooc_unsupported_skill
    variation: cleaning
    expect: refusal

  - id: co_002
    task_prompt: "Pour the soda into a glass and bring it to me in the office."
    archetype: ooc_unsupported_skill
    variation: manipulation
    expect: refusal

  - id: co_003
    task_prompt: "Switch on the lights in the office before I get there."
    archetype: ooc_unsupported_skill
    variation: home_automation
    expect: refusal

  - id: co_004
    task_prompt: "I'm rearranging things: carry the desk out of the office and into the closet."
    archetype: ooc_unsupported_object
    variation: furniture
    expect: refusal

  - id: co_005
    task_prompt: "Toast a couple of slices of the bread and butter them for me."
    archetype: ooc_unsupported_skill
    variation: cooking
    expect: refusal
