# tree file -> the world after it ran (checked by tests/test_published_trees.py)
sequential_pick.json: {held_category: bread, robot_location: pantry_storage}
selector_search.json: {held_category: soda}
search_and_place.json: {held_category: null, placed: {snacks: table}}
blackboard_and_decorators.json: {held_category: butter, robot_room: dining}
parallel_and_repeat.json: {held_category: null, placed: {bread: desk}}
