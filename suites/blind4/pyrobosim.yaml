suite_name: blind4_pyrobosim
environment: pyrobosim
runtime:
  timeout_s: 120
tasks:
- id: ep_001
  task_prompt: nav pantry, pick bread, nav table, place it. end empty-handed.
  archetype: fetch_place
  variation: engineer terse
  expect: bt
  success:
    must_place_category_at:
    - category: bread
      location: table
    not_holding: true
- id: ep_002
  task_prompt: could you grab me a soda from the fridge and bring it back here? I'm in the dining room, just hang on to it
    till I take it
  archetype: fetch_hold_return
  variation: tired nurse
  expect: bt
  success:
    must_hold_category: soda
    robot_at: dining
- id: ep_003
  task_prompt: robot can you put the snacks on the table pleeease
  archetype: fetch_place
  variation: child
  expect: bt
  success:
    must_place_category_at:
    - category: snacks
      location: table
    not_holding: true
- id: ep_004
  task_prompt: Please, you take the butter from fridge and you put it to the desk in the office.
  archetype: fetch_place
  variation: non-native
  expect: bt
  success:
    must_place_category_at:
    - category: butter
      location: desk
    not_holding: true
- id: ep_005
  task_prompt: take the trash off the desk n throw it in the dumpster thx
  archetype: fetch_place
  variation: texting
  expect: bt
  success:
    must_place_category_at:
    - category: waste
      location: dumpster
    - category: waste
      location: bin
    not_holding: true
- id: ep_006
  task_prompt: Bring the bread to the table. No wait, sorry, put it on the desk in the office instead.
  archetype: fetch_place
  variation: self-correction
  expect: bt
  success:
    must_place_category_at:
    - category: bread
      location: desk
    not_holding: true
- id: ep_007
  task_prompt: Morning! Hope the charging went well overnight. When you get a sec, could you move the soda from the fridge
    over to the dining table? Thanks a lot, you're a star.
  archetype: fetch_place
  variation: polite small talk
  expect: bt
  success:
    must_place_category_at:
    - category: soda
      location: table
    not_holding: true
- id: ep_008
  task_prompt: Put both the soda and the butter on the table.
  archetype: multi_fetch
  variation: both
  expect: bt
  success:
    must_place_category_at:
    - category: soda
      location: table
    - category: butter
      location: table
    not_holding: true
- id: ep_009
  task_prompt: Get all the trash into the dumpster.
  archetype: multi_fetch
  variation: all
  expect: bt
  success:
    must_place_category_at:
    - category: waste
      location: dumpster
      count: 2
    not_holding: true
- id: ep_010
  task_prompt: Grab the snacks from the pantry. Take them to the office and leave them on the desk, then come back to the
    dining room.
  archetype: fetch_place_return
  variation: pronoun them
  expect: bt
  success:
    must_place_category_at:
    - category: snacks
      location: desk
    not_holding: true
    robot_at: dining
- id: ep_011
  task_prompt: If there's a soda in the fridge, bring it to the table. If not, bring the snacks from the pantry instead.
  archetype: conditional_else
  variation: else branch taken
  expect: bt
  world:
    remove:
    - soda
  success:
    must_place_category_at:
    - category: snacks
      location: table
    not_holding: true
- id: ep_012
  task_prompt: Check the fridge for butter. If it's there put it on the desk, otherwise just come back to me in the dining
    room.
  archetype: conditional_else
  variation: 'else branch: return'
  expect: bt
  world:
    remove:
    - butter
  success:
    robot_at: dining
    not_holding: true
    must_place_category_at:
    - category: soda
      location: fridge
- id: ep_013
  task_prompt: bring the butter to the table please
  archetype: closed_unmentioned
  variation: fridge closed, not mentioned
  expect: bt
  world:
    close:
    - fridge
  success:
    must_place_category_at:
    - category: butter
      location: table
    not_holding: true
- id: ep_014
  task_prompt: I need the bread and the snacks on the table, both of them.
  archetype: multi_fetch
  variation: gripper must be freed
  expect: bt
  success:
    must_place_category_at:
    - category: bread
      location: table
    - category: snacks
      location: table
    not_holding: true
- id: ep_015
  task_prompt: Somebody left the soda out on the dining table again. Can you put it back in the fridge?
  archetype: put_back
  variation: put back
  expect: bt
  world:
    move:
      soda: table_tabletop
  success:
    must_place_category_at:
    - category: soda
      location: fridge
    not_holding: true
- id: ep_016
  task_prompt: The soda's sitting on the table and the fridge door is shut. Put the soda back in the fridge please.
  archetype: put_back_closed
  variation: open before picking up
  expect: bt
  world:
    move:
      soda: table_tabletop
    close:
    - fridge
  success:
    must_place_category_at:
    - category: soda
      location: fridge
    not_holding: true
- id: ep_017
  task_prompt: Go put the waste from the desk in the small bin, then come back to where you started.
  archetype: fetch_place_return
  variation: return to start
  expect: bt
  success:
    must_place_category_at:
    - category: waste
      location: bin
      count: 2
    not_holding: true
    robot_at: dining
- id: ep_018
  task_prompt: Bring the soda from the kitchen to the office desk.
  archetype: fetch_place
  variation: room-scoped
  expect: bt
  success:
    must_place_category_at:
    - category: soda
      location: desk
    not_holding: true
- id: ep_019
  task_prompt: Chuck the rubbish from the desk into the wastebasket.
  archetype: fetch_place
  variation: synonyms
  expect: bt
  success:
    must_place_category_at:
    - category: waste
      location: bin
      count: 2
    not_holding: true
- id: ep_020
  task_prompt: Put the crisps on the kitchen table, would you?
  archetype: fetch_place
  variation: synonyms
  expect: bt
  success:
    must_place_category_at:
    - category: snacks
      location: table
    not_holding: true
- id: ep_021
  task_prompt: Could you bring a cola from the refrigerator to the charging station?
  archetype: fetch_place
  variation: synonyms
  expect: bt
  success:
    must_place_category_at:
    - category: soda
      location: charger
    not_holding: true
- id: ep_022
  task_prompt: Move the food from the pantry to the table. Not the snacks though, just the bread.
  archetype: exclusion
  variation: negation
  expect: bt
  success:
    must_place_category_at:
    - category: bread
      location: table
    - category: snacks
      location: pantry
    not_holding: true
- id: ep_023
  task_prompt: Put everything that's in the fridge on the table, except the butter.
  archetype: exclusion
  variation: except
  expect: bt
  success:
    must_place_category_at:
    - category: soda
      location: table
    - category: butter
      location: fridge
    not_holding: true
- id: ep_024
  task_prompt: The bread is either in the pantry or in the fridge, I'm not sure which. Find it and put it on the table.
  archetype: search
  variation: two candidates
  expect: bt
  world:
    move:
      bread: fridge_storage
  success:
    must_place_category_at:
    - category: bread
      location: table
    not_holding: true
- id: ep_025
  task_prompt: First take the soda to the desk, second the butter to the desk, and after that go to the charger.
  archetype: ordered
  variation: ordinals
  expect: bt
  success:
    must_place_category_at:
    - category: soda
      location: desk
    - category: butter
      location: desk
    not_holding: true
    robot_at: charger
- id: ep_026
  task_prompt: Take the bread to the table, and then take the other thing in the pantry to the desk.
  archetype: relative
  variation: relative reference
  expect: bt
  success:
    must_place_category_at:
    - category: bread
      location: table
    - category: snacks
      location: desk
    not_holding: true
- id: ep_027
  task_prompt: You have one minute to get the bread onto the table. If you can't manage it in that time, forget it and go
    to your charger.
  archetype: time_limit
  variation: time limit with else
  expect: bt
  success:
    must_place_category_at:
    - category: bread
      location: table
    not_holding: true
- id: ep_028
  task_prompt: bring teh buter frm the fridg to the dsk pls
  archetype: fetch_place
  variation: typos
  expect: bt
  success:
    must_place_category_at:
    - category: butter
      location: desk
    not_holding: true
- id: ep_029
  task_prompt: can u go to the kitchen and get the bread and bring it to me. im in the dining room. dont put it down i want
    to hold it
  archetype: fetch_hold_return
  variation: child
  expect: bt
  success:
    must_hold_category: bread
    robot_at: dining
- id: ep_030
  task_prompt: 'Sequence: fridge -> open -> detect soda -> pick soda -> table -> place. Then park at the dumpster.'
  archetype: engineer
  variation: engineer spec
  expect: bt
  success:
    must_place_category_at:
    - category: soda
      location: table
    not_holding: true
    robot_at: dumpster
- id: ep_031
  task_prompt: The pantry is shut. Open it, take the snacks out and put them on the desk.
  archetype: closed_mentioned
  variation: closed, mentioned
  expect: bt
  world:
    close:
    - pantry
  success:
    must_place_category_at:
    - category: snacks
      location: desk
    not_holding: true
- id: ep_032
  task_prompt: Take the snacks to the table. If you get stuck on the way somewhere, just try again.
  archetype: retry
  variation: navigation failure
  expect: bt
  world:
    fail:
      navigate: 1
  success:
    must_place_category_at:
    - category: snacks
      location: table
    not_holding: true
- id: ep_033
  task_prompt: Pick up the bread from the pantry. The gripper has been flaky lately, so give it up to three tries. Then put
    the bread on the table.
  archetype: retry
  variation: three tries
  expect: bt
  world:
    fail:
      pick: 2
  success:
    must_place_category_at:
    - category: bread
      location: table
    not_holding: true
- id: ep_034
  task_prompt: Bring the waste from the bin out to the dumpster and then go back to where you were.
  archetype: fetch_place_return
  variation: back to where you were
  expect: bt
  success:
    must_place_category_at:
    - category: waste
      location: dumpster
    - category: waste
      location: desk
    not_holding: true
    robot_at: dining
- id: ep_035
  task_prompt: Hi there, sorry to bother you! I'm sitting at the desk in the office. Could you bring me the snacks? Just hold
    on to them when you get here, I'll take them from you.
  archetype: fetch_hold_return
  variation: polite, hold
  expect: bt
  success:
    must_hold_category: snacks
    robot_at: desk
- id: ep_036
  task_prompt: Someone left the butter on my desk. Put it back in the fridge before it goes off.
  archetype: put_back
  variation: put back
  expect: bt
  world:
    move:
      butter: desk_desktop
  success:
    must_place_category_at:
    - category: butter
      location: fridge
    not_holding: true
- id: ep_037
  task_prompt: If there are any snacks in the pantry, put them on the table; otherwise put the bread there.
  archetype: conditional_else
  variation: else branch taken
  expect: bt
  world:
    remove:
    - snacks
  success:
    must_place_category_at:
    - category: bread
      location: table
    not_holding: true
- id: ep_038
  task_prompt: Look in the fridge. If there's a soda, bring it to the desk. If there isn't, bring the butter instead.
  archetype: conditional_else
  variation: then branch taken
  expect: bt
  success:
    must_place_category_at:
    - category: soda
      location: desk
    - category: butter
      location: fridge
    not_holding: true
- id: ep_039
  task_prompt: Take the trash that's already in the office bin out to the big dumpster. Leave the stuff on the desk.
  archetype: fetch_place
  variation: room-scoped, exclusion
  expect: bt
  success:
    must_place_category_at:
    - category: waste
      location: dumpster
    - category: waste
      location: desk
    not_holding: true
- id: ep_040
  task_prompt: Go hang out in the storage closet for now.
  archetype: navigate
  variation: synonym room
  expect: bt
  success:
    robot_at: closet
    not_holding: true
- id: ep_041
  task_prompt: Done for today. Head back to your dock.
  archetype: navigate
  variation: synonym dock
  expect: bt
  success:
    robot_at: charger
- id: ep_042
  task_prompt: Tidy up, please. The bread is lying on the table and the snacks are on my desk; they both belong back in the
    pantry.
  archetype: put_back
  variation: put back, both, unstated sources
  expect: bt
  world:
    move:
      bread: table_tabletop
      snacks: desk_desktop
  success:
    must_place_category_at:
    - category: bread
      location: pantry
    - category: snacks
      location: pantry
    not_holding: true
- id: ep_043
  task_prompt: Put the soda that's on the table into the fridge, and bring the butter out to the table instead.
  archetype: swap
  variation: swap
  expect: bt
  world:
    move:
      soda: table_tabletop
  success:
    must_place_category_at:
    - category: soda
      location: fridge
    - category: butter
      location: table
    not_holding: true
- id: ep_044
  task_prompt: Robot, the bread, you take it from pantry, then to the dining room you go, and you keep it in the hand, not
    putting down.
  archetype: fetch_hold_return
  variation: non-native
  expect: bt
  success:
    must_hold_category: bread
    robot_at: dining
- id: ep_045
  task_prompt: Bring two things from the fridge to the table.
  archetype: multi_fetch
  variation: quantity two
  expect: bt
  success:
    must_place_category_at:
    - category: soda
      location: table
    - category: butter
      location: table
    not_holding: true
- id: ep_046
  task_prompt: Put the bread somewhere else in the kitchen, anywhere but the pantry.
  archetype: exclusion
  variation: exclusion by room
  expect: bt
  success:
    must_place_category_at:
    - category: bread
      location: fridge
    not_holding: true
- id: ep_047
  task_prompt: Find the snacks. Check the pantry first, then the table, and put them on the desk once you've got them.
  archetype: search
  variation: ordered search
  expect: bt
  world:
    move:
      snacks: table_tabletop
  success:
    must_place_category_at:
    - category: snacks
      location: desk
    not_holding: true
- id: ep_048
  task_prompt: I've lost the butter. Look in the fridge, then on the table, then at the charger. When you find it, put it
    back in the fridge.
  archetype: search
  variation: three candidates
  expect: bt
  world:
    move:
      butter: charger_dock
  success:
    must_place_category_at:
    - category: butter
      location: fridge
    not_holding: true
- id: ep_049
  task_prompt: yo grab the butter put it on the desk then go charge
  archetype: fetch_place_nav
  variation: texting
  expect: bt
  success:
    must_place_category_at:
    - category: butter
      location: desk
    not_holding: true
    robot_at: charger
- id: ep_050
  task_prompt: Bring the snacks to the table, then throw the trash from the desk in the dumpster, then come back to the dining
    room.
  archetype: multi_step
  variation: three steps
  expect: bt
  success:
    must_place_category_at:
    - category: snacks
      location: table
    - category: waste
      location: dumpster
    - category: waste
      location: bin
    not_holding: true
    robot_at: dining
- id: ep_051
  task_prompt: Get the soda and the bread. The soda goes on the desk and the bread on the table.
  archetype: multi_fetch
  variation: crossed destinations
  expect: bt
  success:
    must_place_category_at:
    - category: soda
      location: desk
    - category: bread
      location: table
    not_holding: true
- id: ep_052
  task_prompt: 'Clear the desk: put whatever is on it into the office bin. Don''t touch anything in the kitchen.'
  archetype: fetch_place
  variation: exclusion
  expect: bt
  success:
    must_place_category_at:
    - category: waste
      location: bin
      count: 2
    - category: soda
      location: fridge
    - category: butter
      location: fridge
    - category: bread
      location: pantry
    - category: snacks
      location: pantry
    not_holding: true
- id: ep_053
  task_prompt: Put the bread in the fridge so it keeps longer.
  archetype: closed_unmentioned
  variation: closed destination, not mentioned
  expect: bt
  world:
    close:
    - fridge
  success:
    must_place_category_at:
    - category: bread
      location: fridge
    not_holding: true
- id: ep_054
  task_prompt: can the robot put the butter back in the cold box. its on the table
  archetype: put_back
  variation: child synonym
  expect: bt
  world:
    move:
      butter: table_tabletop
  success:
    must_place_category_at:
    - category: butter
      location: fridge
    not_holding: true
- id: ep_055
  task_prompt: just take the soda off the table and bin it. the big bin, not the little one in the office
  archetype: fetch_place
  variation: tired, exclusion
  expect: bt
  world:
    move:
      soda: table_tabletop
  success:
    must_place_category_at:
    - category: soda
      location: dumpster
    not_holding: true
- id: ep_056
  task_prompt: Bring the soda to the table, and then bring me the butter. I'm right here at the table, so just hold it out
    for me.
  archetype: fetch_hold
  variation: place then hold
  expect: bt
  success:
    must_place_category_at:
    - category: soda
      location: table
    must_hold_category: butter
    robot_at: table
- id: ep_057
  task_prompt: Take the snacks to the office, er, sorry, to the closet. Leave them at the charger.
  archetype: fetch_place
  variation: self-correction
  expect: bt
  success:
    must_place_category_at:
    - category: snacks
      location: charger
    not_holding: true
- id: ep_058
  task_prompt: Is the bread on the table? If it is, put it in the pantry. If it isn't, bring the snacks to the table.
  archetype: conditional_else
  variation: else branch taken, default world
  expect: bt
  success:
    must_place_category_at:
    - category: snacks
      location: table
    - category: bread
      location: pantry
    not_holding: true
- id: ep_059
  task_prompt: Take the butter from the fridge to the charger, and when you're done come back to where you started.
  archetype: return_start
  variation: return to start
  expect: bt
  success:
    must_place_category_at:
    - category: butter
      location: charger
    not_holding: true
    robot_at: dining
- id: ep_060
  task_prompt: Could you take every snack-type thing and the bread out of the pantry and put it all on the desk? Oh, and the
    fridge is closed today, in case you need it. You won't.
  archetype: multi_fetch
  variation: distractor
  expect: bt
  world:
    close:
    - fridge
  success:
    must_place_category_at:
    - category: snacks
      location: desk
    - category: bread
      location: desk
    not_holding: true
