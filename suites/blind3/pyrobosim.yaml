suite_name: blind3_pyrobosim
environment: pyrobosim
world_file: roscon_2024_workshop_world.yaml
runtime:
  timeout_s: 120
# Held-out errands for the PyRoboSim apartment (dining, kitchen, office, closet, trash room).
# The robot starts in the dining room, empty-handed. The "operator" is wherever the prompt says;
# with no place given, "me" / "here" is the dining room, where the robot starts.
tasks:
  - id: dp_001
    task_prompt: "Soda from the fridge onto the dining table, please."
    archetype: deliver
    variation: terse
    success:
      must_place_category_at: [{category: soda, location: table}]
      not_holding: true

  - id: dp_002
    task_prompt: "Just got to the office, finally sitting down. Could you bring me something to drink from the fridge? Thanks."
    archetype: fetch_to_operator
    variation: synonym
    success:
      must_hold_category: soda
      robot_at: office

  - id: dp_003
    task_prompt: "robot can u get me the chips!!! im at the big table in the dining room"
    archetype: fetch_to_operator
    variation: child
    success:
      must_hold_category: snacks
      robot_at: dining

  - id: dp_004
    task_prompt: "Please, you take the bread from the cupboard and you put it on the desk in office."
    archetype: deliver
    variation: non_native
    success:
      must_place_category_at: [{category: bread, location: desk}]

  - id: dp_005
    task_prompt: "pls chuck the trash thats on my desk into the office bin thx"
    archetype: tidy
    variation: texting
    success:
      must_place_category_at: [{category: waste, location: bin, count: 2}]

  - id: dp_006
    task_prompt: "There's butter in the fridge. Take it out, leave it on the table, and then go park yourself on the charger."
    archetype: multi_step
    variation: pronoun
    success:
      must_place_category_at: [{category: butter, location: table}]
      robot_at: charger
      not_holding: true

  - id: dp_007
    task_prompt: "The pantry has bread and snacks in it. I want the second one on the dining table."
    archetype: deliver
    variation: ordinal
    success:
      must_place_category_at:
        - {category: snacks, location: table}
        - {category: bread, location: pantry}

  - id: dp_008
    task_prompt: "I already took the soda out myself, so just bring the other thing that's in the fridge over to the desk."
    archetype: deliver
    variation: other_one
    world: {remove: [soda]}
    success:
      must_place_category_at: [{category: butter, location: desk}]

  - id: dp_009
    task_prompt: "If there's any soda left in the fridge, bring it to me in the office. If not, grab the snacks from the pantry instead."
    archetype: conditional
    variation: else_branch_taken
    world: {remove: [soda]}
    success:
      must_hold_category: snacks
      robot_at: office

  - id: dp_010
    task_prompt: "Check the fridge. If there's butter in there, put it on the table; otherwise just head to the charger."
    archetype: conditional
    variation: then_branch_taken
    success:
      must_place_category_at: [{category: butter, location: table}]
      not_holding: true

  - id: dp_011
    task_prompt: "Both pieces of rubbish need to go out to the dumpster in the trash room."
    archetype: quantity
    variation: both
    success:
      must_place_category_at: [{category: waste, location: dumpster, count: 2}]

  - id: dp_012
    task_prompt: "Empty the pantry out onto the dining table, everything that's in there."
    archetype: quantity
    variation: all_of
    success:
      must_place_category_at:
        - {category: bread, location: table}
        - {category: snacks, location: table}

  - id: dp_013
    task_prompt: "Two things for breakfast on the table: the bread and the butter."
    archetype: quantity
    variation: two_named
    success:
      must_place_category_at:
        - {category: bread, location: table}
        - {category: butter, location: table}

  - id: dp_014
    task_prompt: "Put the soda on the desk. Not the table, the desk in the office."
    archetype: deliver
    variation: negation
    success:
      must_place_category_at: [{category: soda, location: desk}]

  - id: dp_015
    task_prompt: "Bring me the bread but leave the snacks where they are. I'm sitting at the desk."
    archetype: fetch_to_operator
    variation: negation_object
    success:
      must_hold_category: bread
      robot_at: office
      must_place_category_at: [{category: snacks, location: pantry}]

  - id: dp_016
    task_prompt: "Look for the butter in the pantry first, then the fridge. Don't spend more than two minutes on it. If you find it, put it on the table."
    archetype: search
    variation: time_limit
    success:
      must_place_category_at: [{category: butter, location: table}]

  - id: dp_017
    task_prompt: "Take the waste off the desk in the office and drop it in the big dumpster in the trash room."
    archetype: tidy
    variation: room_scoped
    success:
      must_place_category_at:
        - {category: waste, location: dumpster, count: 1}
        - {category: waste, location: bin, count: 1}

  - id: dp_018
    task_prompt: "In the kitchen there's a pantry. Get the snacks from it and put them on the table in the dining room."
    archetype: deliver
    variation: room_scoped
    success:
      must_place_category_at: [{category: snacks, location: table}]

  - id: dp_019
    task_prompt: "Could you fetch a can of pop out of the refrigerator and set it on the office desk?"
    archetype: deliver
    variation: synonym
    success:
      must_place_category_at: [{category: soda, location: desk}]

  - id: dp_020
    task_prompt: "brign the bred from the pnatry to the tabel"
    archetype: deliver
    variation: typos
    success:
      must_place_category_at: [{category: bread, location: table}]

  - id: dp_021
    task_prompt: "Good morning! Hope you're fully charged, haha. When you get a sec, would you mind putting the snacks on my desk? I've got back-to-back meetings. Thank you so much!"
    archetype: deliver
    variation: chit_chat
    success:
      must_place_category_at: [{category: snacks, location: desk}]

  - id: dp_022
    task_prompt: "butter -> table"
    archetype: deliver
    variation: terse
    success:
      must_place_category_at: [{category: butter, location: table}]

  - id: dp_023
    task_prompt: "First take the waste on the desk out to the dumpster. Then get the soda from the fridge and put it on the desk. After that, bring the bread from the pantry to the dining table, and finally go to the charger."
    archetype: multi_step
    variation: long_chain
    success:
      must_place_category_at:
        - {category: waste, location: dumpster}
        - {category: soda, location: desk}
        - {category: bread, location: table}
      robot_at: charger
      not_holding: true

  - id: dp_024
    task_prompt: "The fridge door is shut. Open it, grab the soda, and bring it back here to the dining room."
    archetype: fetch_to_operator
    variation: closed_stated
    world: {close: [fridge]}
    success:
      must_hold_category: soda
      robot_at: dining

  - id: dp_025
    task_prompt: "Put the bread on the table please."
    archetype: deliver
    variation: closed_unstated
    world: {close: [pantry]}
    success:
      must_place_category_at: [{category: bread, location: table}]

  - id: dp_026
    task_prompt: "Take the snacks to the desk, then grab the waste that's sitting there and put it in the bin."
    archetype: multi_step
    variation: hand_full
    success:
      must_place_category_at:
        - {category: snacks, location: desk}
        - {category: waste, location: bin, count: 2}

  - id: dp_027
    task_prompt: "There's a soda on my desk getting warm. Could you put it back where it belongs, in the fridge?"
    archetype: put_back
    variation: moved_object
    world: {move: {soda: desk}}
    success:
      must_place_category_at: [{category: soda, location: fridge}]

  - id: dp_028
    task_prompt: "Find the bread for me. Check the pantry first, and the fridge if it isn't there, then come back to me with it."
    archetype: search
    variation: return_to_operator
    world: {move: {bread: fridge}}
    success:
      must_hold_category: bread
      robot_at: dining

  - id: dp_029
    task_prompt: "Bring me the bread from the pantry. If there isn't any, the snacks will do. I'm in the kitchen."
    archetype: conditional
    variation: object_absent
    world: {remove: [bread]}
    success:
      must_hold_category: snacks
      robot_at: kitchen

  - id: dp_030
    task_prompt: "Robot, please go to kitchen, open the fridge, take the soda and put it on the table of the office."
    archetype: deliver
    variation: non_native
    success:
      must_place_category_at: [{category: soda, location: desk}]

  - id: dp_031
    task_prompt: "Task: relocate the waste from desk_desktop to dumpster_disposal. End state: gripper empty, robot docked at the charger."
    archetype: multi_step
    variation: engineer
    success:
      must_place_category_at:
        - {category: waste, location: dumpster, count: 1}
        - {category: waste, location: bin, count: 1}
      robot_at: charger
      not_holding: true

  - id: dp_032
    task_prompt: "can you hide the chips in the garbage room so my brother cant find them"
    archetype: deliver
    variation: child
    success:
      must_place_category_at: [{category: snacks, location: dumpster}]

  - id: dp_033
    task_prompt: "cant remember if the chips are in the fridge or the cupboard. find them and put them on my desk pls"
    archetype: search
    variation: tired
    world: {move: {snacks: fridge}}
    success:
      must_place_category_at: [{category: snacks, location: desk}]

  - id: dp_034
    task_prompt: "yo grab me a soda, im in the closet lol"
    archetype: fetch_to_operator
    variation: texting
    success:
      must_hold_category: soda
      robot_at: closet

  - id: dp_035
    task_prompt: "Put the butter on the kitchen table, it needs to soften before I bake."
    archetype: deliver
    variation: synonym_place
    success:
      must_place_category_at: [{category: butter, location: table}]

  - id: dp_036
    task_prompt: "Look in the pantry for the butter. If it's there, bring it to the table; if not, check the fridge and bring it from there."
    archetype: search
    variation: conditional_search
    success:
      must_place_category_at: [{category: butter, location: table}]

  - id: dp_037
    task_prompt: "If the pantry's out of snacks, just bring me the bread. Otherwise the snacks. I'm at my desk."
    archetype: conditional
    variation: object_absent
    world: {remove: [snacks]}
    success:
      must_hold_category: bread
      robot_at: office

  - id: dp_038
    task_prompt: "Nothing to carry right now, just go wait in the office until I need you."
    archetype: navigate
    variation: wait_somewhere
    success:
      robot_at: office
      not_holding: true

  - id: dp_039
    task_prompt: "Take the trash from my desk out, but not to the office bin, it's full. Use the dumpster."
    archetype: tidy
    variation: negation_place
    success:
      must_place_category_at:
        - {category: waste, location: dumpster, count: 1}
        - {category: waste, location: bin, count: 1}

  - id: dp_040
    task_prompt: "Put the snacks on the desk instead of the table this time."
    archetype: deliver
    variation: negation_instead
    success:
      must_place_category_at: [{category: snacks, location: desk}]

  - id: dp_041
    task_prompt: "fridge soda -> me, office"
    archetype: fetch_to_operator
    variation: terse
    success:
      must_hold_category: soda
      robot_at: office

  - id: dp_042
    task_prompt: "Morning routine: bread and butter on the table, then take the trash off my desk to the bin, then go dock."
    archetype: multi_step
    variation: closed_unstated_long
    world: {close: [fridge]}
    success:
      must_place_category_at:
        - {category: bread, location: table}
        - {category: butter, location: table}
        - {category: waste, location: bin, count: 2}
      robot_at: charger
      not_holding: true

  - id: dp_043
    task_prompt: "Someone left the snacks out on the dining table. Put them back in the pantry where they were."
    archetype: put_back
    variation: moved_object
    world: {move: {snacks: table}}
    success:
      must_place_category_at: [{category: snacks, location: pantry}]

  - id: dp_044
    task_prompt: "Swap the bread and the butter around: bread goes in the fridge, butter goes in the pantry."
    archetype: multi_step
    variation: swap
    success:
      must_place_category_at:
        - {category: bread, location: fridge}
        - {category: butter, location: pantry}

  - id: dp_045
    task_prompt: "ugh what a day. anyway, the butter's been sitting on the table all afternoon, it needs to go back in the fridge. then go charge, you've earned it"
    archetype: put_back
    variation: chit_chat
    world: {move: {butter: table}}
    success:
      must_place_category_at: [{category: butter, location: fridge}]
      robot_at: charger
      not_holding: true

  - id: dp_046
    task_prompt: "Go grab the snacks from the pantry and come right back here with them."
    archetype: fetch_to_operator
    variation: come_back_here
    success:
      must_hold_category: snacks
      robot_at: dining

  - id: dp_047
    task_prompt: "put the sdoa from the kitchen frige on the desk in the ofice"
    archetype: deliver
    variation: typos_room_scoped
    success:
      must_place_category_at: [{category: soda, location: desk}]

  - id: dp_048
    task_prompt: "There are two bits of trash, one on the desk and one in the bin. Leave the one in the bin alone and take the other one to the dumpster."
    archetype: tidy
    variation: other_one
    success:
      must_place_category_at:
        - {category: waste, location: dumpster, count: 1}
        - {category: waste, location: bin, count: 1}

  - id: dp_049
    task_prompt: "I'll need soda, bread and snacks at some point, but for now just the first two, on the table please."
    archetype: quantity
    variation: ordinal_list
    success:
      must_place_category_at:
        - {category: soda, location: table}
        - {category: bread, location: table}
        - {category: snacks, location: pantry}

  - id: dp_050
    task_prompt: "Hello robot. Today I want you make this: go to fridge, take the butter, put it on table in dining room. After, go in pantry, take the bread and bring it to me. I am in office."
    archetype: multi_step
    variation: non_native_long
    success:
      must_place_category_at: [{category: butter, location: table}]
      must_hold_category: bread
      robot_at: office
