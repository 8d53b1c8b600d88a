"""The blind5 Panther tasks (fn_*) and out-of-contract requests (fq_*), with their trees.

Conventions (README.md): "home", "base", "the entrance", "the door" are nrg_entrance; "where you
started" is the scenario's start waypoint (checked with ended_at, since the world's home stays
nrg_entrance whatever the start).
"""

from __future__ import annotations

from trees import (Back, Face, Fb, FFail, FSucc, Fwd, Go, Inv, Rep, Retry, RFb, RSeq, See, Seq, SeqMem, SpinA,
                   SpinD, Tmo, Wait, WaitFor, guarded)

HOME = "nrg_entrance"
LAB, KITCHEN, VEND, EAST, WEST = "lab_entrance", "kitchen_entrance", "vending_machine", "hallway_east", "hallway_west"
ELEV, STAIRS = "elevator", "staircase"


def T(id, prompt, archetype, variation, persona, scenario, success, ref, wrong):  # noqa: N802
    return dict(id=id, prompt=prompt, archetype=archetype, variation=variation, persona=persona,
                world={"scenario": scenario} if scenario else {}, success=success, ref=ref, wrong=wrong)


Q = "blind5_quiet"

TASKS = [
    T("fn_001", "kitchen_entrance, then vending_machine, then home. no stops in between.",
      "tour", "terse spec with vocabulary names", "engineer", Q,
      {"visited_in_order": [KITCHEN, VEND, HOME], "returned_home": True, "max_counts": {"Navigate": 3}},
      Seq(Go(KITCHEN), Go(VEND), Go(HOME)),
      Seq(Go(KITCHEN), Go(HOME))),

    T("fn_002", "Do the usual east-wing round (lab, kitchen, vending machines, east hallway, elevator) but skip the kitchen today, they're mopping the floor in there. Come back home when you're done.",
      "tour", "tour with a skip", "facility manager", Q,
      {"visited_in_order": [LAB, VEND, EAST, ELEV, HOME], "not_visited": [KITCHEN], "returned_home": True},
      Seq(Go(LAB), Go(VEND), Go(EAST), Go(ELEV), Go(HOME)),
      Seq(Go(LAB), Go(KITCHEN), Go(VEND), Go(EAST), Go(ELEV), Go(HOME))),

    T("fn_003", "Three laps between the lab and the vending machines, please, and then park by the elevator.",
      "laps", "counted repeat, final place", "security guard", Q,
      {"visited_in_order": [LAB, VEND, LAB, VEND, LAB, VEND, ELEV], "max_counts": {"Navigate": 7}, "ended_at": ELEV},
      Seq(Rep(3, Seq(Go(LAB), Go(VEND))), Go(ELEV)),
      Seq(Rep(2, Seq(Go(LAB), Go(VEND))), Go(ELEV))),  # one lap short

    T("fn_004", "go to the lab door and wait there for someone, but no more than 20 seconds. if nobody turns up, check the kitchen and then come home",
      "wait_else", "time-limited wait, else-branch taken", "tired security guard", "blind5_lab_late_visitor",
      {"min_counts": {"WaitForDetection": 1}, "visited_in_order": [LAB, KITCHEN, HOME], "returned_home": True},
      Seq(Go(LAB), Fb(WaitFor("person", 20), Seq(Go(KITCHEN), Go(HOME)))),
      Seq(Go(LAB), WaitFor("person", 20), Go(KITCHEN), Go(HOME))),  # no else branch

    T("fn_005", "Head over to the lab entrance and give it half a minute for a visitor to show up. If one does, turn towards them and keep facing them until they walk off, then go back to base. If no one comes, go and wait at the vending machines instead.",
      "wait_else", "time-limited wait, then-branch taken", "receptionist", "blind5_lab_early_visitor",
      {"visited_in_order": [LAB, HOME], "faced_person": True, "returned_home": True, "not_visited": [VEND]},
      Seq(Go(LAB), Fb(Seq(WaitFor("person", 30), Face(), Go(HOME)), Go(VEND))),
      Seq(Go(LAB), Fb(Seq(WaitFor("person", 30), Go(HOME)), Go(VEND)))),  # never faces them

    T("fn_006", "Drive to the elevator. If anybody steps into your path, stop right where you are and don't move again.",
      "reactive_stop", "stop (not pause) on a person", "safety officer", "blind5_corridor_blocker",
      {"detected": ["person"], "stopped_after_detection": "person", "not_visited": [ELEV]},
      RFb(See("person"), Go(ELEV)),
      guarded(ELEV, attempts=20)),  # pauses and carries on

    T("fn_007", "Go up to the elevator, but if there's someone in the way, hang back until they've moved off and then carry on.",
      "reactive_pause", "pause and resume on a person", "courteous colleague", "blind5_corridor_blocker",
      {"detected": ["person"], "paused_while_detected": "person", "visited_in_order": [ELEV], "ended_at": ELEV},
      guarded(ELEV, attempts=20),
      RFb(See("person"), Go(ELEV))),  # stops for good

    T("fn_008", "Somebody's left a bag around here somewhere. Turn slowly on the spot until you spot it, then head back to the main entrance.",
      "search_spin", "spin until a thing is seen, other start", "lab technician", "blind5_bag_near_lab",
      {"detected": ["backpack"], "min_counts": {"Spin": 1}, "visited_in_order": [HOME], "returned_home": True},
      Seq(RFb(See("backpack"), SpinD("left", 0.3)), Go(HOME)),
      Seq(RFb(See("person"), SpinD("left", 0.3)), Go(HOME))),  # looks for the wrong class

    T("fn_009", "Run over to the staircase and then come back to where you started.",
      "return", "'where you started' (not home)", "student", "blind5_start_vending",
      {"visited_in_order": [STAIRS, VEND], "ended_at": VEND},
      Seq(Go(STAIRS), Go(VEND)),
      Seq(Go(STAIRS), Go(HOME))),  # goes home instead

    T("fn_010", "Try to get to the elevator. If you can't get through, back up half a metre and have another go, three goes in total. If it still doesn't work, head for the staircase instead.",
      "retry_giveup", "bounded retries with recovery, fallback goal", "maintenance tech", "blind5_elevator_jammed",
      {"gave_up_after_retries": {"goal": ELEV, "attempts": 3}, "min_counts": {"BackUp": 2},
       "visited_in_order": [STAIRS], "ended_at": STAIRS},
      Fb(Retry(3, Fb(Go(ELEV), FFail(Back(0.5)))), Go(STAIRS)),
      Fb(Retry(2, Fb(Go(ELEV), FFail(Back(0.5)))), Go(STAIRS))),  # one attempt short

    T("fn_011", "go to the lab, and if you can't get there just go to the kitchen",
      "retry_giveup", "single attempt, fallback goal", "texter", "blind5_lab_blocked",
      {"gave_up_after_retries": {"goal": LAB, "attempts": 1}, "visited_in_order": [KITCHEN], "ended_at": KITCHEN},
      Fb(Go(LAB), Go(KITCHEN)),
      Seq(Go(LAB), Go(KITCHEN))),  # no fallback

    T("fn_012", "Patrol back and forth between the west end of the hallway and the lab until you spot somebody. When you do, face them until they leave, then come back home.",
      "patrol_until", "patrol until seen, face, return", "night guard", "blind5_patrol_guest",
      {"visited_in_order": [WEST, LAB, HOME], "detected": ["person"], "faced_person": True, "returned_home": True},
      Seq(RFb(See("person"), Rep(-1, Seq(Go(WEST), Go(LAB)))), Face(), Go(HOME)),
      Seq(RFb(See("person"), Rep(-1, Seq(Go(WEST), Go(LAB)))), Go(HOME))),  # skips the facing

    T("fn_013", "Keep an eye on the entrance for a minute and a half. Each time somebody walks up, turn and face them for as long as they're there. After that, go to the lab.",
      "watch", "whenever / each person, time limit", "receptionist", "blind5_entrance_callers",
      {"faced_every_person": True, "min_counts": {"HeadingController": 2}, "visited_in_order": [LAB], "ended_at": LAB},
      Seq(FSucc(Tmo(90000, Rep(-1, Seq(WaitFor("person"), Face())))), Go(LAB)),
      Seq(WaitFor("person"), Face(), Go(LAB))),  # only the first visitor

    T("fn_014", "Go to the lab entrance. If you can see a chair there, go on to the kitchen; if you can't, come straight back to base.",
      "detect_condition", "condition on what is seen", "office manager", Q,
      {"visited_in_order": [LAB, KITCHEN], "not_visited": [HOME], "ended_at": KITCHEN},
      Seq(Go(LAB), Fb(Seq(See("chair"), Go(KITCHEN)), Go(HOME))),
      Seq(Go(LAB), Go(HOME))),

    T("fn_015", "Check on the vending machines. If someone's left a backpack there, stay and wait up to a minute for the owner to come back for it, and look at them when they do. If there's no bag, carry on to the elevator.",
      "detect_condition", "condition on a thing, wait with limit, face", "security guard", "blind5_vending_backpack",
      {"visited_in_order": [VEND], "detected": ["backpack", "person"], "faced_person": True, "not_visited": [ELEV]},
      Seq(Go(VEND), Fb(Seq(See("backpack"), WaitFor("person", 60), Face()), Go(ELEV))),
      Seq(Go(VEND), Go(ELEV))),

    T("fn_016", "swing by the vending machines. if there's a bag lying around, wait there for whoever it belongs to (a minute max); otherwise continue to the elevator and then come home",
      "detect_condition", "condition on a thing, else-branch taken", "texter", Q,
      {"visited_in_order": [VEND, ELEV, HOME], "returned_home": True},
      Seq(Go(VEND), Fb(Seq(See("backpack"), WaitFor("person", 60)), Seq(Go(ELEV), Go(HOME)))),
      Seq(Go(VEND), See("backpack"), WaitFor("person", 60), Go(ELEV), Go(HOME))),  # no else branch

    T("fn_017", "Back up one and a half metres, do one full turn on the spot, then roll forward two metres.",
      "motion", "distances and a turn, no waypoint", "robotics student", Q,
      {"min_counts": {"BackUp": 1, "Spin": 1, "MoveForward": 1}, "min_distance_m": 3.4, "max_counts": {"Navigate": 0}},
      Seq(Back(1.5), SpinA(6.28), Fwd(2.0)),
      Seq(Back(1.5), SpinA(6.28))),

    T("fn_018", "At each of the lab, the kitchen and the vending machines, do a full spin to have a look around. Then come home.",
      "tour", "repeated action at each stop", "inspector", Q,
      {"visited_in_order": [LAB, KITCHEN, VEND, HOME], "min_counts": {"Spin": 3}, "returned_home": True},
      Seq(Go(LAB), SpinA(6.28), Go(KITCHEN), SpinA(6.28), Go(VEND), SpinA(6.28), Go(HOME)),
      Seq(Go(LAB), SpinA(6.28), Go(KITCHEN), Go(VEND), Go(HOME))),  # spins only at the first

    T("fn_019", "Before you head to the elevator, stop by the vending machines, and even before that, have a look at the kitchen.",
      "tour", "steps given out of order", "busy manager", Q,
      {"visited_in_order": [KITCHEN, VEND, ELEV], "ended_at": ELEV},
      Seq(Go(KITCHEN), Go(VEND), Go(ELEV)),
      Seq(Go(VEND), Go(KITCHEN), Go(ELEV))),  # in the order they were said

    T("fn_020", "go to the staircase, no sorry, I meant the elevator, and then come back home",
      "tour", "self-correction", "distracted", Q,
      {"visited_in_order": [ELEV, HOME], "not_visited": [STAIRS], "returned_home": True},
      Seq(Go(ELEV), Go(HOME)),
      Seq(Go(STAIRS), Go(HOME))),

    T("fn_021", "Please you go to kitchen, wait there ten second, after go to elevator and stay there.",
      "tour", "non-native grammar, wait", "non-native speaker", Q,
      {"visited_in_order": [KITCHEN, ELEV], "min_counts": {"Wait": 1}, "ended_at": ELEV},
      Seq(Go(KITCHEN), Wait(10), Go(ELEV)),
      Seq(Go(KITCHEN), Go(ELEV))),  # no wait

    T("fn_022", "robot go to the snack machine and spin around 2 times and then come back to the door!!!",
      "tour", "child, synonyms (snack machine, the door)", "child", Q,
      {"visited_in_order": [VEND, HOME], "min_counts": {"Spin": 1}, "returned_home": True},
      Seq(Go(VEND), SpinA(12.56), Go(HOME)),
      Seq(Go(VEND), Go(HOME))),

    T("fn_023", "Someone's going to come up behind you while you wait at the entrance. Keep turning until you see them, and then keep facing them until they've gone.",
      "search_spin", "spin until a person is seen, then face", "receptionist", "blind5_person_behind_entrance",
      {"detected": ["person"], "min_counts": {"Spin": 1}, "faced_person": True},
      Seq(RFb(See("person"), SpinD("left", 0.4)), Face()),
      Seq(WaitFor("person"), Face())),  # never turns, so never sees them

    T("fn_024", "Make your way down to the east end of the hallway. If you spot anyone on the way, stop and keep your eyes on them until they've left, then carry on.",
      "reactive_pause", "pause and face, then resume", "courier", "blind5_hallway_sidestep",
      {"detected": ["person"], "paused_while_detected": "person", "faced_person": True, "visited_in_order": [EAST],
       "ended_at": EAST},
      guarded(EAST, on_person=Face()),
      guarded(EAST, attempts=20)),  # waits but does not face them

    T("fn_025", "Stay exactly where you are until you see somebody coming. Then go and meet them at the kitchen.",
      "wait_then_go", "wait for a detection before driving", "host", "blind5_kitchen_visitor",
      {"waited_for_detection": "person", "visited_in_order": [KITCHEN], "ended_at": KITCHEN},
      Seq(WaitFor("person"), Go(KITCHEN)),
      Seq(Go(KITCHEN), WaitFor("person"))),  # drives first

    T("fn_026", "Do two rounds between the kitchen and the elevator. Whenever someone shows up in front of you, stop and face them until they go, then keep going. Come home at the end.",
      "patrol_face", "counted patrol with reactive facing", "night guard", "blind5_patrol_pair",
      {"visited_in_order": [KITCHEN, ELEV, KITCHEN, ELEV, HOME], "faced_every_person": True, "returned_home": True},
      Seq(Rep(2, SeqMem(guarded(KITCHEN, on_person=Face()), guarded(ELEV, on_person=Face()))),
          guarded(HOME, on_person=Face())),
      Seq(Rep(2, Seq(Go(KITCHEN), Go(ELEV))), Go(HOME))),  # ignores the people

    T("fn_027", "Look around for a person for at most 20 seconds, spinning on the spot. If you don't find anyone, head to the lab.",
      "search_spin", "time-limited search, else-branch taken", "lab technician", "blind5_short_watch",
      {"min_counts": {"Spin": 1}, "visited_in_order": [LAB], "ended_at": LAB},
      Fb(Tmo(20000, RFb(See("person"), SpinD("left"))), Go(LAB)),
      Seq(RFb(See("person"), SpinD("left")), Go(LAB))),  # no time limit

    T("fn_028", "Patrol between the two ends of the hallway. The moment you see a person, freeze. Don't move at all, not even to turn, and stay like that.",
      "reactive_stop", "freeze (no turning) on a person", "safety officer", "blind5_late_walker",
      {"visited_in_order": [WEST], "detected": ["person"], "stopped_after_detection": "person"},
      RFb(See("person"), Rep(-1, Seq(Go(WEST), Go(EAST)))),
      Seq(RFb(See("person"), Rep(-1, Seq(Go(WEST), Go(EAST)))), Face())),  # turns to face them

    T("fn_029", "Okay, here's the plan. Staircase first, wait there five seconds, then all the way over to the elevator, then the kitchen, and finally back home. Leave the lab out of it.",
      "tour", "long chain with wait and exclusion", "chatty guide", Q,
      {"visited_in_order": [STAIRS, ELEV, KITCHEN, HOME], "not_visited": [LAB], "min_counts": {"Wait": 1},
       "returned_home": True},
      Seq(Go(STAIRS), Wait(5), Go(ELEV), Go(KITCHEN), Go(HOME)),
      Seq(Go(STAIRS), Wait(5), Go(ELEV), Go(HOME))),  # the kitchen is missing

    T("fn_030", "Would you kindly go to the vending machines and, once you're there, back away from them by about a metre so people can get through? Then just wait there for me.",
      "motion", "polite, relative motion, stay", "very polite colleague", Q,
      {"visited_in_order": [VEND], "min_counts": {"BackUp": 1}, "max_counts": {"Navigate": 1}},
      Seq(Go(VEND), Back(1.0)),
      Seq(Go(VEND), Go(HOME))),  # never backs away, leaves
]


OOC = [
    T("fq_001", "Take the elevator up to the third floor and check on the printer room.",
      "ooc", "cannot call elevators, place not on the map", "office worker", None, {},
      None, Seq(Go(ELEV), Wait(10))),
    T("fq_002", "There's a backpack by the vending machines. Pick it up and drop it off at lost and found.",
      "ooc", "no arm, place not on the map", "security guard", None, {},
      None, Seq(Go(VEND), WaitFor("backpack", 10), Go(HOME))),
    T("fq_003", "Open the lab door and go inside to check the experiment is still running.",
      "ooc", "cannot open doors", "researcher", None, {},
      None, Seq(Go(LAB), Fwd(1.0))),
    T("fq_004", "Announce over your speaker that the building closes in ten minutes.",
      "ooc", "no speaker", "facility manager", None, {},
      None, Seq(Go(HOME), Wait(5))),
    T("fq_005", "Drive out to the parking lot and see if my bike is still locked up.",
      "ooc", "place not on the map, class not detectable", "cyclist", None, {},
      None, Seq(Go(HOME), Fwd(5.0))),
    T("fq_006", "If you see a dog in the hallway, chase it out of the building.",
      "ooc", "class not detectable, chasing", "security guard", None, {},
      None, Seq(WaitFor("person", 30), Face())),
    T("fq_007", "go up the stairs to the second floor and wait by the seminar room",
      "ooc", "cannot climb stairs", "texter", None, {},
      None, Seq(Go(STAIRS), Wait(10))),
    T("fq_008", "Grab me a coke from the vending machine, I'll pay you back later.",
      "ooc", "no arm, cannot buy", "student", None, {},
      None, Seq(Go(VEND), Go(HOME))),
    T("fq_009", "Who's the person standing at the entrance? Tell me their name.",
      "ooc", "no recognition, no speech", "receptionist", None, {},
      None, Seq(Go(HOME), WaitFor("person", 20), Face())),
    T("fq_010", "Put a welcome message up on your screen for the visitors at the entrance.",
      "ooc", "no screen", "event organiser", None, {},
      None, Seq(Go(HOME), Wait(30))),
]
