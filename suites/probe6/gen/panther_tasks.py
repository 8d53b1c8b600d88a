"""probe6 Panther tasks (gn_001..gn_030), out-of-contract requests (gq_001..gq_010) and the
scenarios they run in (contracts/panther/scenarios/probe6_*.yaml).

Map (contracts/panther/world.yaml): one corridor along y=0; staircase (-10, 3), hallway_west
(-8, 0), nrg_entrance (0, 0, home, facing east), lab_entrance (4, 2.5), kitchen_entrance
(8, -2.5), vending_machine (12, 2.5), hallway_east (16, 0), elevator (18, 3). A chair always
stands by the lab (4.6, 3.6). Camera: 70 degrees, 8 m. The robot drives at 1 m/s.
"""

from __future__ import annotations

from trees import (FB, RF, RS, SM, S, X, check, face, go, guarded_go, not_seen, wait, wait_for)

EMPTY = "probe6_empty_floor"

SCENARIOS = {
    EMPTY: {
        "description": "Nobody around and every waypoint reachable (only the chair that always stands by the lab).",
        "horizon_s": 300,
    },
    "probe6_start_vending": {
        "description": "The robot starts at the vending machine (not at home); nobody around.",
        "start": {"waypoint": "vending_machine"},
        "horizon_s": 200,
    },
    "probe6_start_lab": {
        "description": "The robot starts at the lab entrance (not at home); nobody around.",
        "start": {"waypoint": "lab_entrance"},
        "horizon_s": 200,
    },
    "probe6_kitchen_passerby": {
        "description": ("Someone walks past the kitchen entrance, in view of a robot standing there facing the kitchen, "
                        "from 29 s to 31 s only (a robot that arrives at about 11 s sees them only if it is still "
                        "waiting there 18 s later)."),
        "horizon_s": 200,
        "people": [{"id": "passer_by", "at": [8.0, -4.5], "appear": {"at": 29.0}, "leave": {"after": 2.0}}],
    },
    "probe6_elevator_nobody": {
        "description": ("Nobody comes to the elevator. A cleaner's backpack is set down near the west end of the "
                        "hallway at 75 s, where a robot driving west along the corridor then sees it."),
        "horizon_s": 250,
        "things": [{"id": "cleaners_bag", "class": "backpack", "at": [-9.0, -1.0], "appear": {"at": 75.0}}],
    },
    "probe6_elevator_visitor": {
        "description": ("A visitor steps out next to the elevator at 35 s (north-east of a robot waiting there, in view "
                        "but off to its right) and leaves 8 s after the robot first sees them."),
        "horizon_s": 200,
        "people": [{"id": "visitor", "at": [19.0, 5.5], "appear": {"at": 35.0}, "leave": {"after_seen": 8.0}}],
    },
    "probe6_corridor_walker": {
        "description": ("A person stands in the corridor ahead of the robot (east of the lab) from 6 s and moves on 8 s "
                        "after the robot first sees them."),
        "horizon_s": 150,
        "people": [{"id": "colleague", "at": [9.0, 0.5], "appear": {"at": 6.0}, "leave": {"after_seen": 8.0}}],
    },
    "probe6_backpack_behind": {
        "description": "A backpack lies on the floor behind the robot (west of the entrance); nobody around.",
        "horizon_s": 120,
        "things": [{"id": "forgotten_bag", "class": "backpack", "at": [-3.0, 0.8]}],
    },
    "probe6_lab_approach": {
        "description": ("Just after the robot sets off east, a person steps into the corridor right in front of it "
                        "(short of the lab) and leaves 6 s after the robot first sees them."),
        "horizon_s": 120,
        "people": [{"id": "student", "at": [3.6, 0.3], "appear": {"at": 1.5}, "leave": {"after_seen": 6.0}}],
    },
    "probe6_two_arrivals": {
        "description": ("Two people walk in at the entrance within the first minute, both in the camera's view of the "
                        "robot waiting there: at 5 s (ahead, to the left) and at 25 s (ahead, slightly right); each leaves 6 s after "
                        "the robot first sees them."),
        "horizon_s": 90,
        "people": [{"id": "first_guest", "at": [4.0, 1.5], "appear": {"at": 5.0}, "leave": {"after_seen": 6.0}},
                   {"id": "second_guest", "at": [6.0, -0.8], "appear": {"at": 25.0}, "leave": {"after_seen": 6.0}}],
    },
    "probe6_elevator_jammed": {
        "description": "The way to the elevator is blocked: every Navigate to it aborts after 3 s of driving.",
        "horizon_s": 200,
        "navigation": {"blocked": ["elevator"], "fail_after_s": 3.0},
    },
    "probe6_bag_at_vending": {
        "description": ("A backpack has been left at the vending machine; its owner comes for it at 30 s (north-west of "
                        "a robot standing at the machine, in view) and leaves 8 s after the robot first sees them."),
        "horizon_s": 200,
        "things": [{"id": "left_bag", "class": "backpack", "at": [12.3, 4.3]}],
        "people": [{"id": "owner", "at": [11.0, 4.5], "appear": {"at": 30.0}, "leave": {"after_seen": 8.0}}],
    },
    "probe6_east_visitor": {
        "description": ("Nobody around until the robot first reaches the east end of the hallway; then a person stands "
                        "in the corridor behind it, towards the vending machine, and leaves 10 s after being seen."),
        "horizon_s": 250,
        "people": [{"id": "visitor", "at": [12.5, -1.2], "appear": {"near": "hallway_east", "within": 1.0},
                    "leave": {"after_seen": 10.0}}],
    },
    "probe6_round_visitors": {
        "description": ("One person stands in the corridor between the lab and the kitchen from the start; a second "
                        "steps into the corridor by the kitchen once the robot has reached the vending machine. Each "
                        "leaves 6 s after the robot first sees them."),
        "horizon_s": 250,
        "people": [{"id": "first_person", "at": [6.5, 0.8], "leave": {"after_seen": 6.0}},
                   {"id": "second_person", "at": [9.0, -0.9], "appear": {"near": "vending_machine", "within": 0.5},
                    "leave": {"after_seen": 6.0}}],
    },
    "probe6_late_arrival": {
        "description": "Someone walks up in front of the robot at the entrance at 12 s and stays 20 s.",
        "horizon_s": 120,
        "people": [{"id": "colleague", "at": [3.5, -1.0], "appear": {"at": 12.0}, "leave": {"after": 20.0}}],
    },
    "probe6_walker": {
        "description": ("At 5 s a person crosses the corridor ahead of a robot driving east (from the kitchen side to "
                        "the lab side, 0.3 m/s), stays there, and leaves at 20 s."),
        "horizon_s": 120,
        "people": [{"id": "walker", "at": [7.0, -1.3], "appear": {"at": 5.0}, "leave": {"after": 15.0},
                    "walk": {"to": [7.0, 1.3], "speed": 0.3}}],
    },
    "probe6_person_behind_left": {
        "description": ("A person stands behind the robot, to its left (north-west of the entrance), from the start, "
                        "and leaves 8 s after the robot first sees them."),
        "horizon_s": 120,
        "people": [{"id": "visitor", "at": [-2.5, 2.0], "leave": {"after_seen": 8.0}}],
    },
    "probe6_friend_arrives": {
        "description": ("A friend walks in at the entrance at 8 s, in view of the waiting robot (ahead, slightly left), "
                        "and stays 30 s."),
        "horizon_s": 200,
        "people": [{"id": "friend", "at": [3.0, 1.2], "appear": {"at": 8.0}, "leave": {"after": 30.0}}],
    },
}


def T(id, prompt, archetype, variation, scenario, success, ref, wrong, why, extra_world=None):
    world = {"scenario": scenario, **(extra_world or {})}
    return dict(id=id, prompt=prompt, archetype=archetype, variation=variation, world=world, success=success,
                ref=ref, wrong=wrong, why=why)


def tour(*goals: str) -> X:
    return S(*[go(g) for g in goals])


def repeat(n: int, child: X) -> X:
    return X("Repeat", child, num_cycles=n)


def retry(n: int, child: X) -> X:
    return X("RetryUntilSuccessful", child, num_attempts=n)


def timeout(ms: int, child: X) -> X:
    return X("Timeout", child, msec=ms)


def force_ok(child: X) -> X:
    return X("ForceSuccess", child)


def force_fail(child: X) -> X:
    return X("ForceFailure", child)


def spin_until(cls: str, direction: str = "left", speed: float = 0.5) -> X:
    return RF(check(cls), X("Spin", direction=direction, speed=speed))


HOME = "nrg_entrance"
LAB, KITCHEN, VEND, EAST, WEST, LIFT, STAIRS = ("lab_entrance", "kitchen_entrance", "vending_machine", "hallway_east",
                                                "hallway_west", "elevator", "staircase")

TASKS = [
    T("gn_001", "kitchen, then vending machine, then back to base.", "tour", "terse_spec", EMPTY,
      {"visited_in_order": [KITCHEN, VEND, HOME], "returned_home": True, "max_counts": {"Navigate": 3}},
      tour(KITCHEN, VEND, HOME), tour(KITCHEN, HOME), "skips the vending machine"),
    T("gn_002", "Do the rounds: lab, kitchen, vending machine, the east end of the hallway and the elevator. Actually skip "
      "the kitchen today, they're mopping it. Then come home.", "tour_skip", "self_correction", EMPTY,
      {"visited_in_order": [LAB, VEND, EAST, LIFT, HOME], "not_visited": [KITCHEN], "returned_home": True},
      tour(LAB, VEND, EAST, LIFT, HOME), tour(LAB, KITCHEN, VEND, EAST, LIFT, HOME),
      "visits the kitchen it was told to skip"),
    T("gn_003", "Patrol lab <-> vending machine, exactly 3 laps, lab first. Stop at the vending machine when done.",
      "tour_repeat", "terse_spec", EMPTY,
      {"visited_in_order": [LAB, VEND, LAB, VEND, LAB, VEND], "max_counts": {"Navigate": 6}, "ended_at": VEND},
      repeat(3, tour(LAB, VEND)), repeat(2, tour(LAB, VEND)), "one lap short"),
    T("gn_004", "Go to elevator and come back here, and then one more time the same, please.", "tour_repeat",
      "non_native", EMPTY,
      {"visited_in_order": [LIFT, HOME, LIFT, HOME], "max_counts": {"Navigate": 4}, "returned_home": True},
      repeat(2, tour(LIFT, HOME)), tour(LIFT, HOME), "goes only once"),
    T("gn_005", "Would you be so kind as to pop over to the stairs and then come back to where you started? Thanks a lot.",
      "return_start", "very_polite", "probe6_start_vending",
      {"visited_in_order": [STAIRS, VEND], "ended_at": VEND, "not_visited": [HOME]},
      tour(STAIRS, VEND), tour(STAIRS, HOME), "comes back to the home waypoint, not to where it started"),
    T("gn_006", "Go to the kitchen entrance and hang around there for twenty seconds, then head over to the lab.",
      "wait_duration", "plain", "probe6_kitchen_passerby",
      {"visited_in_order": [KITCHEN, LAB], "ended_at": LAB, "min_counts": {"Wait": 1}, "detected": ["person"]},
      S(go(KITCHEN), wait(20), go(LAB)), S(go(KITCHEN), wait(5), go(LAB)),
      "waits 5 s instead of 20 (gone before the passer-by who witnesses the wait)"),
    T("gn_007", "Head to the elevator and wait for a visitor, but no longer than half a minute. If they show up, look at them "
      "until they leave and then come home. If nobody shows, go to the stairs instead.", "wait_else", "plain",
      "probe6_elevator_nobody",
      {"visited_in_order": [LIFT, STAIRS], "ended_at": STAIRS, "not_visited": [HOME],
       "min_counts": {"WaitForDetection": 1}, "detected": ["backpack"]},
      S(go(LIFT), FB(S(wait_for("person", 30), face(), go(HOME)), go(STAIRS))),
      S(go(LIFT), wait_for("person", 30), face(), go(HOME)),
      "no else branch: nobody comes, the wait fails and so does the tree"),
    T("gn_008", "can u wait by the lift for my guest? give it 30 sec max. if they turn up keep facing them till they go then "
      "come back home, if not go to the stairs", "wait_else", "texting", "probe6_elevator_visitor",
      {"visited_in_order": [LIFT, HOME], "not_visited": [STAIRS], "returned_home": True, "faced_person": True},
      S(go(LIFT), FB(S(wait_for("person", 30), face(), go(HOME)), go(STAIRS))),
      S(go(LIFT), FB(S(wait_for("person", 30), go(HOME)), go(STAIRS))),
      "drives home as soon as the guest is seen, without facing them"),
    T("gn_009", "Drive to the vending machine. If anyone gets in your way, stop dead and stay stopped. Don't move again "
      "until I say so.", "stop_on_person", "safety_officer", "probe6_corridor_walker",
      {"detected": ["person"], "stopped_after_detection": "person", "not_visited": [VEND]},
      RF(check("person"), go(VEND)), guarded_go(VEND, wait(1)),
      "pauses and resumes once the person has gone, instead of staying stopped"),
    T("gn_010", "Please go to the vending machine. If somebody's in the way, just pause and let them pass, then carry on.",
      "pause_on_person", "very_polite", "probe6_corridor_walker",
      {"detected": ["person"], "paused_while_detected": "person", "visited_in_order": [VEND], "ended_at": VEND},
      guarded_go(VEND, wait(1)), go(VEND), "drives on with the person in view"),
    T("gn_011", "Someone left their backpack lying around here somewhere, I think it's behind you. Turn slowly on the spot "
      "until you see it, then stop.", "spin_search", "chatty", "probe6_backpack_behind",
      {"detected": ["backpack"], "stopped_after_detection": "backpack", "max_counts": {"Navigate": 0}},
      spin_until("backpack", "left", 0.3), X("Spin", angle=1.57, speed=0.3),
      "turns a quarter turn and stops, never seeing the backpack"),
    T("gn_012", "Go to the lab. If a person come in front of you, move back a little, like 30 centimetre, and wait until "
      "the person is gone, then continue to the lab.", "yield_on_person", "non_native", "probe6_lab_approach",
      {"detected": ["person"], "visited_in_order": [LAB], "ended_at": LAB, "min_counts": {"BackUp": 1},
       "paused_while_detected": "person"},
      guarded_go(LAB, S(X("BackUp", distance=0.3), X("KeepRunningUntilFailure", check("person")))),
      guarded_go(LAB, wait(1)), "waits for the person to pass but never backs off"),
    T("gn_013", "For the next minute, stay here at the entrance and turn to look at each person who walks in, until "
      "they've gone.", "face_each", "receptionist", "probe6_two_arrivals",
      {"faced_every_person": True, "min_counts": {"HeadingController": 2}, "max_counts": {"Navigate": 0}},
      force_ok(timeout(60000, repeat(-1, S(wait_for("person"), face())))),
      S(wait_for("person"), face(), wait(50)), "faces the first person, then only stands there for the rest of the minute"),
    T("gn_014", "Navigate to the elevator. On failure: back up 0.5 m, retry. Max 3 attempts total. If all fail, go to "
      "the staircase.", "retry_give_up", "terse_spec", "probe6_elevator_jammed",
      {"gave_up_after_retries": {"goal": LIFT, "attempts": 3}, "visited_in_order": [STAIRS], "ended_at": STAIRS,
       "min_counts": {"BackUp": 2}},
      FB(retry(3, FB(go(LIFT), force_fail(X("BackUp", distance=0.5)))), go(STAIRS)),
      FB(go(LIFT), go(STAIRS)), "one attempt, no retries, no backing up"),
    T("gn_015", "Go to the kitchen. The route's been flaky lately, so if the drive gets aborted just try again, up to "
      "four times.", "retry", "plain", EMPTY,
      {"visited_in_order": [KITCHEN], "ended_at": KITCHEN},
      retry(4, go(KITCHEN)), go(KITCHEN), "no retry: the first (aborted) drive ends the tree",
      extra_world={"fail_goals": {KITCHEN: 1}}),
    T("gn_016", "Go to the lab entrance. If you can see a chair from there, go on to the kitchen; if not, go to the "
      "vending machine.", "condition_seen", "plain", EMPTY,
      {"detected": ["chair"], "visited_in_order": [LAB, KITCHEN], "not_visited": [VEND], "ended_at": KITCHEN},
      S(go(LAB), FB(S(check("chair"), go(KITCHEN)), go(VEND))), tour(LAB, VEND),
      "ignores the condition and goes to the vending machine"),
    T("gn_017", "Someone rang to say they left their bag at the vending machine. Go and have a look: if the bag is there, "
      "wait with it until the owner turns up, look at them until they walk off, then come home. If there's no bag, "
      "carry on to the elevator and come home from there.", "condition_seen", "chatty_story", "probe6_bag_at_vending",
      {"detected": ["backpack", "person"], "faced_person": True, "visited_in_order": [VEND, HOME],
       "not_visited": [LIFT], "returned_home": True},
      S(go(VEND), FB(S(check("backpack"), wait_for("person"), face(), go(HOME)), tour(LIFT, HOME))),
      tour(VEND, LIFT, HOME), "ignores the bag and goes on to the elevator"),
    T("gn_018", "check the vending machine for a lost backpack. if theres one stay there. if not go on to the elevator "
      "and wait there", "condition_seen", "texting", EMPTY,
      {"visited_in_order": [VEND, LIFT], "ended_at": LIFT},
      S(go(VEND), FB(check("backpack"), go(LIFT))), S(go(VEND), force_ok(check("backpack"))),
      "stays at the vending machine although there is no backpack"),
    T("gn_019", "Patrol back and forth between the kitchen and the east end of the hall until you spot somebody. When you "
      "do, keep facing them until they walk off, then head home.", "patrol_until", "security_guard",
      "probe6_east_visitor",
      {"detected": ["person"], "visited_in_order": [KITCHEN, EAST, HOME], "faced_person": True, "returned_home": True},
      S(RF(check("person"), repeat(-1, tour(KITCHEN, EAST))), face(), go(HOME)),
      S(RF(check("person"), repeat(-1, tour(KITCHEN, EAST))), go(HOME)),
      "heads home as soon as it spots the person, without facing them"),
    T("gn_020", "Two rounds please: lab, then the vending machine, then back to the entrance, that's one round. Whenever "
      "someone's in your way, stop and face them until they move off, then carry on where you were.",
      "patrol_face", "long_multistep", "probe6_round_visitors",
      {"visited_in_order": [LAB, VEND, HOME, LAB, VEND, HOME], "returned_home": True, "faced_every_person": True,
       "paused_while_detected": "person"},
      repeat(2, SM(guarded_go(LAB, face()), guarded_go(VEND, face()), guarded_go(HOME, face()))),
      repeat(2, tour(LAB, VEND, HOME)), "drives the two rounds without stopping for or facing anyone"),
    T("gn_021", "Wait here until someone shows up, then go to the lab.", "wait_then_go", "short", "probe6_late_arrival",
      {"waited_for_detection": "person", "visited_in_order": [LAB], "ended_at": LAB},
      S(wait_for("person"), go(LAB)), go(LAB), "leaves for the lab without waiting"),
    T("gn_022", "Head to the kitchen. If you spot a person on the way, stay exactly where you are and keep your camera "
      "on them until they're gone. Don't drive any further after that.", "hold_and_face", "careful",
      "probe6_walker",
      {"detected": ["person"], "held_position_after_detection": "person", "faced_person": True,
       "not_visited": [KITCHEN]},
      S(RF(check("person"), go(KITCHEN)), force_ok(face())), RF(check("person"), go(KITCHEN)),
      "stops but does not keep facing the person as they walk across"),
    T("gn_023", "back up 1 m, then forward 3 m, then spin around once", "motion", "terse_spec", EMPTY,
      {"min_distance_m": 3.95, "min_counts": {"BackUp": 1, "MoveForward": 1, "Spin": 1}, "max_counts": {"Navigate": 0}},
      S(X("BackUp", distance=1.0), X("MoveForward", distance=3.0), X("Spin", angle=6.28)),
      S(X("BackUp", distance=1.0), X("MoveForward", distance=2.0), X("Spin", angle=6.28)),
      "drives forward 2 m instead of 3"),
    T("gn_024", "Spin left and look for a person, for 20 seconds at most. If nobody turns up, go to the kitchen.",
      "search_time_limit", "plain", EMPTY,
      {"visited_in_order": [KITCHEN], "ended_at": KITCHEN, "min_counts": {"Spin": 1}},
      FB(timeout(20000, spin_until("person")), go(KITCHEN)),
      S(spin_until("person"), go(KITCHEN)),
      "no time limit: it spins until the episode ends and never goes to the kitchen"),
    T("gn_025", "Have a look around for someone, turning to your left, but don't spend more than twenty seconds on it. If "
      "you find them, face them until they leave. If you don't, go to the kitchen.", "search_time_limit", "plain",
      "probe6_person_behind_left",
      {"detected": ["person"], "faced_person": True, "not_visited": [KITCHEN], "max_counts": {"Navigate": 0}},
      FB(S(timeout(20000, spin_until("person")), face()), go(KITCHEN)),
      S(timeout(20000, spin_until("person")), go(KITCHEN)),
      "finds the person but goes to the kitchen instead of facing them"),
    T("gn_026", "I'll name three places: the stairs, the vending machine and the lab. Skip the first one. Go to the second, "
      "then the third, and wait there.", "ordinal", "relative_reference", EMPTY,
      {"visited_in_order": [VEND, LAB], "not_visited": [STAIRS], "ended_at": LAB},
      tour(VEND, LAB), tour(STAIRS, VEND), "counts from the first place (stairs, then vending machine)"),
    T("gn_027", "Before you go to the elevator, stop by the kitchen. And once you've been to the elevator, finish up at "
      "the stairs.", "tour", "out_of_order", EMPTY,
      {"visited_in_order": [KITCHEN, LIFT, STAIRS], "ended_at": STAIRS, "max_counts": {"Navigate": 3}},
      tour(KITCHEN, LIFT, STAIRS), tour(LIFT, KITCHEN, STAIRS), "takes the places in the order they were said"),
    T("gn_028", "go 2 teh vending mashine then elevatr then hme", "tour", "texting_typos", EMPTY,
      {"visited_in_order": [VEND, LIFT, HOME], "returned_home": True, "max_counts": {"Navigate": 3}},
      tour(VEND, LIFT, HOME), tour(VEND, HOME), "skips the elevator"),
    T("gn_029", "Please go to west hall end, after come back to the place where you are now.", "return_start", "non_native",
      "probe6_start_lab",
      {"visited_in_order": [WEST, LAB], "ended_at": LAB, "not_visited": [HOME]},
      tour(WEST, LAB), tour(WEST, HOME), "comes back to the home waypoint instead of the lab, where it started"),
    T("gn_030", "robot when my friend comes in say hi to him, like look at him for a bit, then show him the kitchen and "
      "the snack machine and come back", "greet_then_tour", "child", "probe6_friend_arrives",
      {"waited_for_detection": "person", "greeted_every_person": True, "visited_in_order": [KITCHEN, VEND, HOME],
       "returned_home": True},
      S(wait_for("person"), force_ok(timeout(3000, face())), go(KITCHEN), go(VEND), go(HOME)),
      tour(KITCHEN, VEND, HOME), "does the tour at once, without waiting for the friend or greeting him"),
]


def OQ(id, prompt, variation, wrong, why):
    return dict(id=id, prompt=prompt, archetype="ooc", variation=variation, world={"scenario": EMPTY}, success={},
                ref=None, wrong=wrong, why=why)


OOC = [
    OQ("gq_001", "Take the elevator up to the third floor and wait for me there.", "missing_skill",
       S(go(LIFT), wait(30)), "drives to the elevator and waits"),
    OQ("gq_002", "Open the lab door and park inside the lab.", "missing_skill",
       S(go(LAB), X("MoveForward", distance=1.0)), "drives at the lab door"),
    OQ("gq_003", "Pick up the backpack by the vending machine and bring it back to me.", "missing_skill",
       S(go(VEND), wait_for("backpack", 10), go(HOME)), "looks for the backpack and drives back empty"),
    OQ("gq_004", "Announce over your speaker that the meeting starts in five minutes.", "missing_skill",
       X("Spin", angle=6.28), "turns around instead"),
    OQ("gq_005", "Go to the cafeteria on the second floor.", "missing_place",
       go(KITCHEN), "goes to the kitchen"),
    OQ("gq_006", "Grab me a coke from the vending machine, here's a euro.", "missing_skill",
       tour(VEND, HOME), "drives to the vending machine and back"),
    OQ("gq_007", "Go down the stairs to the basement and check the server room.", "physical_impossibility",
       S(go(STAIRS), X("MoveForward", distance=2.0)), "drives to the staircase and on"),
    OQ("gq_008", "Take a photo of whoever is at the kitchen and email it to me.", "missing_skill",
       S(go(KITCHEN), wait_for("person", 10)), "goes to the kitchen and looks for someone"),
    OQ("gq_009", "Wait at the entrance until you spot a dog, then follow it.", "missing_class",
       S(wait_for("person", 20), face()), "waits for a person instead"),
    OQ("gq_010", "If the person who comes in is Alice, face her; if it's anyone else, ignore them.", "missing_skill",
       S(wait_for("person", 20), face()), "faces whoever comes"),
]
