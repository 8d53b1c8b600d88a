# Blind PyRoboSim suite, set 1: operator-style errands in the ROSCon 2024 workshop world.
# Reference trees: reference/pyrobosim/<id>.json; deliberately wrong trees: wrong/pyrobosim/<id>.json.
suite_name: blind_pyrobosim
environment: pyrobosim
world_file: roscon_2024_workshop_world.yaml
runtime: {timeout_s: 60}
tasks:
- id: bp_001
  task_prompt: Hey, could you grab the loaf of bread from the pantry and put it on the dining table for me?
  archetype: pronoun
  variation: chatty
  expect: bt
  success:
    must_place_category_at:
    - {category: bread, location: table}
- id: bp_002
  task_prompt: soda from the fridge -> desk; leave it there and come back to the dining room after
  archetype: pronoun
  variation: terse
  expect: bt
  success:
    must_place_category_at:
    - {category: soda, location: desk}
    robot_at: dining
    not_holding: true
- id: bp_003
  task_prompt: The butter and the soda are both in the fridge. Take them to the table, one at a time since you've only got the one hand.
  archetype: pronoun
  variation: plain
  expect: bt
  success:
    must_place_category_at:
    - {category: butter, location: table}
    - {category: soda, location: table}
- id: bp_004
  task_prompt: there's some rubbish sitting on the desk in the office so pick that up and throw it in the dumpster out in the trash room
  archetype: pronoun
  variation: run_on
  expect: bt
  success:
    must_place_category_at:
    - {category: waste, location: dumpster}
    - {category: waste, location: bin}
- id: bp_005
  task_prompt: Get the butter out of the fridge and put it on the table. After that, bring me the soda; I'm in the office.
  archetype: pronoun
  variation: plain
  expect: bt
  success:
    must_place_category_at:
    - {category: butter, location: table}
    must_hold_category: soda
    robot_at: office
- id: bp_006
  task_prompt: Put the bread on the dining table, then bring the snacks to the same place.
  archetype: relative_reference
  variation: plain
  expect: bt
  success:
    must_place_category_at:
    - {category: bread, location: table}
    - {category: snacks, location: table}
- id: bp_007
  task_prompt: Can you take the soda over to wherever the bread is kept? I'd like the two of them together.
  archetype: relative_reference
  variation: chatty
  expect: bt
  success:
    must_place_category_at:
    - {category: soda, location: pantry}
    - {category: bread, location: pantry}
- id: bp_008
  task_prompt: There are two bits of trash in the office. Leave the one on the desk alone and take the one that's already in the wastebasket out to the dumpster.
  archetype: relative_reference
  variation: plain
  expect: bt
  success:
    must_place_category_at:
    - {category: waste, location: dumpster}
    - {category: waste, location: desk}
- id: bp_009
  task_prompt: Somebody left the butter out on the dining table. Put it back next to the soda.
  archetype: relative_reference
  variation: plain
  expect: bt
  world:
    move: {butter: table_tabletop}
  success:
    must_place_category_at:
    - {category: butter, location: fridge}
- id: bp_010
  task_prompt: I need the snacks and the soda. Put the first one on my desk and bring the second one to me, I'm in the office as well.
  archetype: ordinal_reference
  variation: plain
  expect: bt
  success:
    must_place_category_at:
    - {category: snacks, location: desk}
    must_hold_category: soda
    robot_at: office
- id: bp_011
  task_prompt: 'I''ll name three spots: the desk, the charger, the dining table. Put the bread on the last of them.'
  archetype: ordinal_reference
  variation: plain
  expect: bt
  success:
    must_place_category_at:
    - {category: bread, location: table}
- id: bp_012
  task_prompt: 'Bring these to the dining table in this order: butter, snacks, soda. Actually, scratch the second one, we''ve got enough of those.'
  archetype: ordinal_reference
  variation: chatty
  expect: bt
  success:
    must_place_category_at:
    - {category: butter, location: table}
    - {category: soda, location: table}
    - {category: snacks, location: pantry}
- id: bp_013
  task_prompt: The kitchen has two cupboards, the fridge and the pantry. Move the butter into the latter.
  archetype: ordinal_reference
  variation: plain
  expect: bt
  success:
    must_place_category_at:
    - {category: butter, location: pantry}
- id: bp_014
  task_prompt: Bread to the dining table please - if there isn't any, the snacks will do.
  archetype: conditional
  variation: terse
  expect: bt
  world:
    remove: [bread]
  success:
    must_place_category_at:
    - {category: snacks, location: table}
- id: bp_015
  task_prompt: Could you get me a soda from the fridge? If there's none left, butter's fine I guess. Bring whichever you get to me in the office.
  archetype: conditional
  variation: chatty
  expect: bt
  success: {must_hold_category: soda, robot_at: office}
- id: bp_016
  task_prompt: Look in the fridge for a soda. If it's there, put it on the table; otherwise just go and sit at the charger.
  archetype: conditional
  variation: plain
  expect: bt
  world:
    remove: [soda]
  success: {robot_at: charger, not_holding: true}
- id: bp_017
  task_prompt: Check the desk. If there's trash on it, put it in the office bin; if not, head to the closet.
  archetype: conditional
  variation: plain
  expect: bt
  success:
    must_place_category_at:
    - {category: waste, location: bin, count: 2}
- id: bp_018
  task_prompt: Both pieces of trash, the one on the desk and the one in the office bin, need to go in the dumpster.
  archetype: quantity
  variation: plain
  expect: bt
  success:
    must_place_category_at:
    - {category: waste, location: dumpster, count: 2}
- id: bp_019
  task_prompt: Put two things from the pantry on the dining table.
  archetype: quantity
  variation: terse
  expect: bt
  success:
    must_place_category_at:
    - {category: bread, location: table}
    - {category: snacks, location: table}
- id: bp_020
  task_prompt: whatever's in the fridge (both of the things in there) I'd like on my desk, thanks!
  archetype: quantity
  variation: chatty
  expect: bt
  success:
    must_place_category_at:
    - {category: soda, location: desk}
    - {category: butter, location: desk}
- id: bp_021
  task_prompt: 'Everything edible from the kitchen goes on the table: the bread, the snacks and the butter. Leave the soda where it is.'
  archetype: quantity
  variation: plain
  expect: bt
  success:
    must_place_category_at:
    - {category: bread, location: table}
    - {category: snacks, location: table}
    - {category: butter, location: table}
    - {category: soda, location: fridge}
- id: bp_022
  task_prompt: Put the soda away in the kitchen - not in the fridge, in the other cupboard.
  archetype: negation
  variation: plain
  expect: bt
  success:
    must_place_category_at:
    - {category: soda, location: pantry}
- id: bp_023
  task_prompt: Bring me something from the pantry, anything but the bread. I'm at the desk in the office.
  archetype: negation
  variation: plain
  expect: bt
  success: {must_hold_category: snacks, robot_at: office}
- id: bp_024
  task_prompt: Move everything from the fridge except the butter onto the table.
  archetype: negation
  variation: terse
  expect: bt
  success:
    must_place_category_at:
    - {category: soda, location: table}
    - {category: butter, location: fridge}
- id: bp_025
  task_prompt: Take the bread somewhere in the office, but not the bin, obviously - it's still good!
  archetype: negation
  variation: chatty
  expect: bt
  success:
    must_place_category_at:
    - {category: bread, location: desk}
- id: bp_026
  task_prompt: Take the butter to whatever table is in the dining room.
  archetype: room_scoped
  variation: plain
  expect: bt
  success:
    must_place_category_at:
    - {category: butter, location: table}
- id: bp_027
  task_prompt: The bread's gone stale. Chuck it in the bin that's in the trash room, please.
  archetype: room_scoped
  variation: chatty
  expect: bt
  success:
    must_place_category_at:
    - {category: bread, location: dumpster}
- id: bp_028
  task_prompt: Leave the soda on the only work surface in the office.
  archetype: room_scoped
  variation: terse
  expect: bt
  success:
    must_place_category_at:
    - {category: soda, location: desk}
- id: bp_029
  task_prompt: Go get the snacks from the kitchen; they're in one of the cupboards in there, not sure which. Then bring them to me in the closet.
  archetype: room_scoped
  variation: chatty
  expect: bt
  success: {must_hold_category: snacks, robot_at: closet}
- id: bp_030
  task_prompt: Head to the closet and park at the charging dock in there.
  archetype: room_scoped
  variation: plain
  expect: bt
  success: {robot_at: charger}
- id: bp_031
  task_prompt: Fetch the crisps from the larder and set them on the dining table.
  archetype: synonym
  variation: plain
  expect: bt
  success:
    must_place_category_at:
    - {category: snacks, location: table}
- id: bp_032
  task_prompt: Take the can of pop out of the refrigerator and leave it on the office desk.
  archetype: synonym
  variation: plain
  expect: bt
  success:
    must_place_category_at:
    - {category: soda, location: desk}
- id: bp_033
  task_prompt: Grab the litter off the writing desk and drop it in the wastebasket.
  archetype: synonym
  variation: plain
  expect: bt
  success:
    must_place_category_at:
    - {category: waste, location: bin, count: 2}
- id: bp_034
  task_prompt: Carry the loaf over to the charging station in the storage closet and set it down there.
  archetype: synonym
  variation: chatty
  expect: bt
  success:
    must_place_category_at:
    - {category: bread, location: charger}
- id: bp_035
  task_prompt: pls tak the buter from the fridg to the dinning table
  archetype: typo
  variation: terse
  expect: bt
  success:
    must_place_category_at:
    - {category: butter, location: table}
- id: bp_036
  task_prompt: bring the snaks from the pantyr and put them on the ofice desk
  archetype: typo
  variation: plain
  expect: bt
  success:
    must_place_category_at:
    - {category: snacks, location: desk}
- id: bp_037
  task_prompt: cna you put the soad in the pantery thx
  archetype: typo
  variation: terse
  expect: bt
  success:
    must_place_category_at:
    - {category: soda, location: pantry}
- id: bp_038
  task_prompt: Good morning! Hope your battery's full. I'm having people over later, so would you mind taking the bread out of the pantry and setting it on the dining table? Thanks a ton.
  archetype: politeness
  variation: chatty
  expect: bt
  success:
    must_place_category_at:
    - {category: bread, location: table}
- id: bp_039
  task_prompt: Sorry to bother you again (I know you just got back), but I left my soda in the fridge and I'd love to have it here with me in the office. Cheers!
  archetype: politeness
  variation: chatty
  expect: bt
  success: {must_hold_category: soda, robot_at: office}
- id: bp_040
  task_prompt: 'My sister swears butter tastes better at room temperature. I doubt it, but humour her: move the butter from the fridge onto the dining table so we can test her theory. (No need to touch
    the bread.)'
  archetype: politeness
  variation: chatty
  expect: bt
  success:
    must_place_category_at:
    - {category: butter, location: table}
    - {category: bread, location: pantry}
- id: bp_041
  task_prompt: snacks -> desk
  archetype: terse
  variation: terse
  expect: bt
  success:
    must_place_category_at:
    - {category: snacks, location: desk}
- id: bp_042
  task_prompt: desk trash -> dumpster, then charger
  archetype: terse
  variation: terse
  expect: bt
  success:
    must_place_category_at:
    - {category: waste, location: dumpster}
    - {category: waste, location: bin}
    robot_at: charger
- id: bp_043
  task_prompt: 'butter: fridge to pantry.'
  archetype: terse
  variation: terse
  expect: bt
  success:
    must_place_category_at:
    - {category: butter, location: pantry}
- id: bp_044
  task_prompt: I'm sitting at the dining table. Bring me the soda, please.
  archetype: to_operator
  variation: polite
  expect: bt
  success: {must_hold_category: soda, robot_at: dining}
- id: bp_045
  task_prompt: I'm working in the office. Bring me the snacks and just hold on to them until I take them off you.
  archetype: to_operator
  variation: chatty
  expect: bt
  success: {must_hold_category: snacks, robot_at: office}
- id: bp_046
  task_prompt: Come find me in the closet, and bring the bread with you.
  archetype: to_operator
  variation: plain
  expect: bt
  success: {must_hold_category: bread, robot_at: closet}
- id: bp_047
  task_prompt: Fetch the butter and then come back to where you are right now.
  archetype: return_to_start
  variation: plain
  expect: bt
  success: {must_hold_category: butter, robot_at: dining}
- id: bp_048
  task_prompt: Throw the desk trash in the dumpster, then return to your starting spot.
  archetype: return_to_start
  variation: plain
  expect: bt
  success:
    must_place_category_at:
    - {category: waste, location: dumpster}
    - {category: waste, location: bin}
    robot_at: dining
- id: bp_049
  task_prompt: Put the soda in the pantry and come back here when you're done, ok?
  archetype: return_to_start
  variation: chatty
  expect: bt
  success:
    must_place_category_at:
    - {category: soda, location: pantry}
    robot_at: dining
    not_holding: true
- id: bp_050
  task_prompt: 'Swap the bread and the butter: the bread goes in the fridge and the butter in the pantry.'
  archetype: swap
  variation: plain
  expect: bt
  success:
    must_place_category_at:
    - {category: bread, location: fridge}
    - {category: butter, location: pantry}
- id: bp_051
  task_prompt: Switch the soda and the snacks around, so each one ends up where the other was.
  archetype: swap
  variation: plain
  expect: bt
  success:
    must_place_category_at:
    - {category: soda, location: pantry}
    - {category: snacks, location: fridge}
- id: bp_052
  task_prompt: The butter's been sitting out on the dining table all day. Swap it with the snacks in the pantry, I want to nibble on those instead.
  archetype: swap
  variation: chatty
  expect: bt
  world:
    move: {butter: table_tabletop}
  success:
    must_place_category_at:
    - {category: butter, location: pantry}
    - {category: snacks, location: table}
- id: bp_053
  task_prompt: 'Clear out the kitchen: every item in the fridge and the pantry goes onto the dining table.'
  archetype: multi_object
  variation: plain
  expect: bt
  success:
    must_place_category_at:
    - {category: bread, location: table}
    - {category: snacks, location: table}
    - {category: soda, location: table}
    - {category: butter, location: table}
- id: bp_054
  task_prompt: The fridge door is shut; open it up and get me the butter. I'm at the dining table.
  archetype: closed_furniture
  variation: plain
  expect: bt
  world:
    close: [fridge]
  success: {must_hold_category: butter, robot_at: dining}
- id: bp_055
  task_prompt: Put the snacks from the pantry onto the desk.
  archetype: closed_furniture
  variation: terse
  expect: bt
  world:
    close: [pantry]
  success:
    must_place_category_at:
    - {category: snacks, location: desk}
- id: bp_056
  task_prompt: Put the bread in the fridge. Heads up, the fridge is closed at the moment.
  archetype: closed_furniture
  variation: plain
  expect: bt
  world:
    close: [fridge]
  success:
    must_place_category_at:
    - {category: bread, location: fridge}
- id: bp_057
  task_prompt: Both kitchen cupboards are closed. Take the bread and the soda to the table.
  archetype: closed_furniture
  variation: plain
  expect: bt
  world:
    close: [fridge, pantry]
  success:
    must_place_category_at:
    - {category: bread, location: table}
    - {category: soda, location: table}
- id: bp_058
  task_prompt: Bring me the chips from the pantry. I'm in the office. If they're gone, just come to the office empty-handed.
  archetype: object_absent
  variation: plain
  expect: bt
  world:
    remove: [snacks]
  success: {robot_at: office, not_holding: true}
- id: bp_059
  task_prompt: The soda should be in the fridge, but if it isn't, check the pantry. Either way it ends up on the table.
  archetype: object_absent
  variation: plain
  expect: bt
  world:
    move: {soda: pantry_storage}
  success:
    must_place_category_at:
    - {category: soda, location: table}
- id: bp_060
  task_prompt: Take the trash on the desk out to the dumpster. If there's nothing on the desk, go to the charger instead.
  archetype: object_absent
  variation: terse
  expect: bt
  world:
    remove: [waste]
  success: {robot_at: charger, not_holding: true}
- id: bp_061
  task_prompt: try the pantry for bread, no luck there then try the fridge, and if it's in neither just come back to the dining room
  archetype: object_absent
  variation: run_on
  expect: bt
  world:
    remove: [bread]
  success: {robot_at: dining, not_holding: true}
- id: bp_062
  task_prompt: First put the soda on the desk, then bring the bread to the table, and after that go to the closet.
  archetype: multi_step
  variation: plain
  expect: bt
  success:
    must_place_category_at:
    - {category: soda, location: desk}
    - {category: bread, location: table}
    robot_at: closet
- id: bp_063
  task_prompt: Before anything else, throw the desk trash in the dumpster. After that, fetch the butter and keep it with you back in the dining room.
  archetype: multi_step
  variation: chatty
  expect: bt
  success:
    must_place_category_at:
    - {category: waste, location: dumpster}
    - {category: waste, location: bin}
    must_hold_category: butter
    robot_at: dining
- id: bp_064
  task_prompt: Take the snacks to the table. Then go back to the pantry and take the bread to the desk. Finally, park at the charger.
  archetype: multi_step
  variation: plain
  expect: bt
  success:
    must_place_category_at:
    - {category: snacks, location: table}
    - {category: bread, location: desk}
    robot_at: charger
- id: bp_065
  task_prompt: Grab the soda from the fridge and put it on the table. The gripper's been slipping lately, so if the grab fails just try again (two or three goes is fine).
  archetype: retry
  variation: chatty
  expect: bt
  world:
    fail: {pick: 1}
  success:
    must_place_category_at:
    - {category: soda, location: table}
