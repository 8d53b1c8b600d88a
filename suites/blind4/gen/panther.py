from lib import *

SCEN = {
 "blind4_quiet": {"description": "Nobody around; every waypoint reachable (the lab chair stands where it always does).", "horizon_s": 300},
 "blind4_visitor_northeast": {"description": "A visitor walks up north-east of the NRG entrance after 10 s, in the camera's view of a robot facing east but off its heading, and leaves 6 s after the robot first sees them.",
    "horizon_s": 120, "people": [{"id": "visitor", "at": [5.0, 2.0], "appear": {"at": 10.0}, "leave": {"after_seen": 6.0}}]},
 "blind4_person_behind_start": {"description": "Someone stands in the corridor west of the NRG entrance from the start, behind the robot (out of view); they leave 10 s after the robot first sees them.",
    "horizon_s": 120, "people": [{"id": "visitor", "at": [-4.0, 0.5], "leave": {"after_seen": 10.0}}]},
 "blind4_corridor_blocker": {"description": "From 3 s on a person stands in the corridor east of the lab, in the way of a robot driving east; they move on 8 s after the robot first sees them.",
    "horizon_s": 150, "people": [{"id": "passer_by", "at": [9.0, 0.3], "appear": {"at": 3.0}, "leave": {"after_seen": 8.0}}]},
 "blind4_start_vending": {"description": "The robot starts at the vending machine; nobody around.", "start": {"waypoint": "vending_machine"}, "horizon_s": 300},
 "blind4_start_kitchen": {"description": "The robot starts at the kitchen entrance; nobody around.", "start": {"waypoint": "kitchen_entrance"}, "horizon_s": 300},
 "blind4_two_callers": {"description": "Two people come up to the NRG entrance one after the other, ahead of the robot but off its heading; each leaves 6 s after the robot first sees them.",
    "horizon_s": 60, "people": [{"id": "first_caller", "at": [4.0, 2.0], "appear": {"at": 5.0}, "leave": {"after_seen": 6.0}},
                                {"id": "second_caller", "at": [6.0, 0.5], "appear": {"at": 25.0}, "leave": {"after_seen": 6.0}}]},
 "blind4_east_hall_person": {"description": "When the robot first comes close to the east end of the hallway, a person steps into the corridor behind it, west of there; they leave 5 s after being seen.",
    "horizon_s": 200, "people": [{"id": "visitor", "at": [13.0, 0.5], "appear": {"near": "hallway_east", "within": 1.0}, "leave": {"after_seen": 5.0}}]},
 "blind4_elevator_blocked": {"description": "The way to the elevator is blocked: every Navigate to it aborts after 3 s of driving.",
    "horizon_s": 200, "navigation": {"blocked": ["elevator"], "fail_after_s": 3.0}},
 "blind4_backpack_kitchen": {"description": "A backpack lies on the floor just south of the kitchen entrance (in view of a robot standing there).",
    "horizon_s": 150, "things": [{"id": "left_bag", "class": "backpack", "at": [8.0, -4.0]}]},
 "blind4_vending_person": {"description": "When the robot reaches the vending machine, a person is standing in front of it; they leave 8 s after being seen.",
    "horizon_s": 150, "people": [{"id": "buyer", "at": [12.0, 4.2], "appear": {"near": "vending_machine", "within": 1.0}, "leave": {"after_seen": 8.0}}]},
 "blind4_patrol_pair": {"description": "One person stands in the corridor between the lab and the kitchen from the start; a second steps into the corridor west of the east hallway once the robot has first reached it. Each leaves 6 s after the robot first sees them.",
    "horizon_s": 250, "people": [{"id": "first_person", "at": [10.0, 0.5], "leave": {"after_seen": 6.0}},
                                 {"id": "second_person", "at": [14.0, -0.5], "appear": {"near": "hallway_east", "within": 0.6}, "leave": {"after_seen": 6.0}}]},
 "blind4_late_arrival": {"description": "Nobody until 15 s; then a person walks up ahead of the robot at the NRG entrance and leaves 5 s after being seen.",
    "horizon_s": 120, "people": [{"id": "visitor", "at": [5.0, 0.8], "appear": {"at": 15.0}, "leave": {"after_seen": 5.0}}]},
 "blind4_backpack_behind": {"description": "A backpack lies in the corridor south-west of the NRG entrance, behind the robot.",
    "horizon_s": 150, "things": [{"id": "bag", "class": "backpack", "at": [-3.0, -1.2]}]},
}

T = []
def t(id, arche, prompt, scenario, success, ref, wrong, extra=None, variation=None):
    world = {"scenario": scenario}
    world.update(extra or {})
    T.append(dict(id=id, archetype=arche, variation=variation, prompt=prompt, world=world, success=success, ref=X(ref), wrong=X(wrong)))

LAB, KIT, VEN, HE, HW, EL, ST, HOME = "lab_entrance", "kitchen_entrance", "vending_machine", "hallway_east", "hallway_west", "elevator", "staircase", "nrg_entrance"

t("en_001", "tour", "Navigate: lab_entrance, vending_machine, elevator. Then return to home.", "blind4_quiet",
  {"visited_in_order": [LAB, VEN, EL, HOME], "returned_home": True},
  S(N(LAB), N(VEN), N(EL), N(HOME)), S(N(LAB), N(EL), N(HOME)), variation="engineer")

t("en_002", "tour_skip", "Do the usual round of the floor for me: lab, kitchen, vending machines, east hallway. Skip the kitchen today though, they're mopping in there. Then back home.", "blind4_quiet",
  {"visited_in_order": [LAB, VEN, HE, HOME], "not_visited": [KIT], "returned_home": True},
  S(N(LAB), N(VEN), N(HE), N(HOME)), S(N(LAB), N(KIT), N(VEN), N(HE), N(HOME)), variation="skip")

t("en_003", "laps", "Patrol between the lab and the vending machine: three laps, lab to vending machine each time, so you finish at the vending machine.", "blind4_quiet",
  {"visited_in_order": [LAB, VEN, LAB, VEN, LAB, VEN], "ended_at": VEN, "max_counts": {"Navigate": 6}},
  REP(3, S(N(LAB), N(VEN))), REP(2, S(N(LAB), N(VEN))), variation="three laps")

t("en_004", "laps", "Do two laps: west end of the hallway, then the east end. After that come home.", "blind4_quiet",
  {"visited_in_order": [HW, HE, HW, HE, HOME], "returned_home": True, "max_counts": {"Navigate": 5}},
  S(REP(2, S(N(HW), N(HE))), N(HOME)), S(N(HW), N(HE), N(HOME)), variation="two laps")

t("en_005", "wait_else", "Wait here at the entrance for up to 20 seconds for a visitor. If someone shows up, face them until they leave; if nobody comes, go to the lab.", "blind4_quiet",
  {"ended_at": LAB, "visited_in_order": [LAB]},
  FB(S(WFD("person", 20), HC()), N(LAB)), FB(S(WFD("person"), HC()), N(LAB)), variation="time limit, nobody comes")

t("en_006", "wait_else", "Wait here up to 30 seconds for somebody. If someone comes, turn to face them until they go, then head to the lab. If no one turns up, go to the kitchen instead.", "blind4_visitor_northeast",
  {"faced_person": True, "ended_at": LAB, "not_visited": [KIT]},
  FB(S(WFD("person", 30), HC(), N(LAB)), N(KIT)), FB(S(WFD("person", 30), N(LAB)), N(KIT)), variation="time limit, someone comes")

t("en_007", "search_spin", "Someone's supposed to be around here somewhere. Turn slowly on the spot until you spot them, then keep facing them.", "blind4_person_behind_start",
  {"detected": ["person"], "faced_person": True, "held_position_after_detection": "person"},
  S(RF(CD("person"), SPIN(direction="left", speed=0.3)), HC()), S(WFD("person"), HC()), variation="spin until seen")

t("en_008", "stop_on_person", "Drive to the east hallway. If anyone steps in front of you, stop right there and stay stopped.", "blind4_corridor_blocker",
  {"stopped_after_detection": "person", "not_visited": [HE]},
  RF(CD("person"), N(HE)), guarded_nav(HE), variation="stop")

t("en_009", "pause_on_person", "Head over to the east hallway. If someone's in your way, wait until they've moved and then carry on.", "blind4_corridor_blocker",
  {"paused_while_detected": "person", "ended_at": HE},
  guarded_nav(HE), N(HE), variation="pause and resume")

t("en_010", "return_start", "Run down to the staircase and then come back here.", "blind4_start_vending",
  {"visited_in_order": [ST, VEN], "ended_at": VEN},
  S(N(ST), N(VEN)), S(N(ST), N(HOME)), variation="here = start")

t("en_011", "return_home", "Go take a look at the elevator, then head home.", "blind4_start_kitchen",
  {"visited_in_order": [EL, HOME], "returned_home": True},
  S(N(EL), N(HOME)), S(N(EL), N(KIT)), variation="home differs from start")

t("en_012", "react_people", "Stand at the entrance and whenever somebody comes by, turn to face them until they walk off. Keep doing that.", "blind4_two_callers",
  {"faced_every_person": True, "max_counts": {"Navigate": 1}},
  S(N(HOME), REP(-1, S(WFD("person"), HC()))), S(N(HOME), REP(-1, S(WFD("person"), W(5)))), variation="whenever")

t("en_013", "spin_then_go", "Do a full turn on the spot, then go to the lab.", "blind4_quiet",
  {"min_counts": {"Spin": 1}, "ended_at": LAB},
  S(SPIN(angle=6.28), N(LAB)), S(N(LAB)), variation="spin")

t("en_014", "repeat_wait", "Go from home to the vending machine and back three times, pausing 5 seconds at the machine each time.", "blind4_quiet",
  {"visited_in_order": [VEN, HOME, VEN, HOME, VEN, HOME], "min_counts": {"Wait": 3, "Navigate": 6}, "returned_home": True},
  REP(3, S(N(VEN), W(5), N(HOME))), REP(3, S(N(VEN), N(HOME))), variation="three times with a wait")

t("en_015", "patrol_until", "Patrol between the kitchen and the east hallway until you see somebody, then come back home.", "blind4_east_hall_person",
  {"detected": ["person"], "returned_home": True},
  S(RF(CD("person"), REP(-1, S(N(KIT), N(HE)))), N(HOME)), S(REP(-1, S(N(KIT), N(HE))), N(HOME)), variation="until seen")

t("en_016", "retry_give_up", "Try to get to the elevator, backing up a bit after each failed try. If you still can't get there after three tries, go to the stairs instead.", "blind4_elevator_blocked",
  {"gave_up_after_retries": {"goal": EL, "attempts": 3}, "ended_at": ST, "min_counts": {"BackUp": 2}},
  FB(RETRY(3, FB(N(EL), FF(BACK(0.5)))), N(ST)), FB(RETRY(2, FB(N(EL), FF(BACK(0.5)))), N(ST)), variation="three tries then fallback")

t("en_017", "retry", "Go to the lab. If it doesn't work the first time, back up half a metre and try once more.", "blind4_quiet",
  {"ended_at": LAB, "min_counts": {"BackUp": 1}, "max_counts": {"Navigate": 2}},
  RETRY(2, FB(N(LAB), FF(BACK(0.5)))), N(LAB), extra={"fail_goals": {LAB: 1}}, variation="one retry")

t("en_018", "tour_exclusion", "Please robot, go to kitchen, after go to lab, after come to entrance. Not go to vending machine.", "blind4_quiet",
  {"visited_in_order": [KIT, LAB, HOME], "not_visited": [VEN], "returned_home": True},
  S(N(KIT), N(LAB), N(HOME)), S(N(KIT), N(VEN), N(LAB), N(HOME)), variation="non-native")

t("en_019", "tour", "go stairs then elevator then home thx", "blind4_quiet",
  {"visited_in_order": [ST, EL, HOME], "returned_home": True},
  S(N(ST), N(EL), N(HOME)), S(N(ST), N(EL)), variation="texting")

t("en_020", "wait", "Go to the vending machine, no sorry, the kitchen, and wait there for half a minute, then come home.", "blind4_quiet",
  {"visited_in_order": [KIT, HOME], "not_visited": [VEN], "min_counts": {"Wait": 1}, "returned_home": True},
  S(N(KIT), W(30), N(HOME)), S(N(VEN), W(30), N(HOME)), variation="self-correction")

t("en_021", "check_else", "Go to the kitchen and check whether someone left a backpack there. If you see one, stay there. If not, come back home.", "blind4_backpack_kitchen",
  {"detected": ["backpack"], "ended_at": KIT},
  S(N(KIT), FB(WFD("backpack", 5), N(HOME))), S(N(KIT), N(HOME)), variation="then branch")

t("en_022", "check_else", "Swing by the lab and look for a backpack for up to 10 seconds. If there's none, head to the elevator; otherwise come home.", "blind4_quiet",
  {"visited_in_order": [LAB, EL], "ended_at": EL},
  S(N(LAB), FB(S(WFD("backpack", 10), N(HOME)), N(EL))), S(N(LAB), FB(S(WFD("backpack"), N(HOME)), N(EL))), variation="else branch, time limit")

t("en_023", "react_person", "Go to the vending machine. If you see somebody there, face them until they leave, then go home.", "blind4_vending_person",
  {"visited_in_order": [VEN, HOME], "faced_person": True, "returned_home": True},
  S(N(VEN), FS(S(WFD("person", 5), HC())), N(HOME)), S(N(VEN), N(HOME)), variation="conditional facing")

t("en_024", "patrol_react", "Patrol lab, vending machine, east hallway, twice round. Whenever someone's in your way, stop and face them until they leave, then keep going.", "blind4_patrol_pair",
  {"visited_in_order": [LAB, VEN, HE, LAB, VEN, HE], "faced_every_person": True},
  REP(2, SM(faced_nav(LAB), faced_nav(VEN), faced_nav(HE))), REP(2, SM(N(LAB), N(VEN), N(HE))), variation="patrol with facing")

t("en_025", "wait_for", "just go sit at the entrance and dont move till someone shows up. then drive over to the lab", "blind4_late_arrival",
  {"waited_for_detection": "person", "ended_at": LAB},
  S(N(HOME), WFD("person"), N(LAB)), S(N(LAB), WFD("person")), variation="tired")

t("en_026", "tour", "Hi! Hope you're charged up. Would you mind checking on the staircase and the west hallway for me, stairs first, and then pop back over to the lab? Cheers.", "blind4_quiet",
  {"visited_in_order": [ST, HW, LAB], "ended_at": LAB},
  S(N(ST), N(HW), N(LAB)), S(N(HW), N(ST), N(LAB)), variation="polite")

t("en_027", "search_else", "Spin around once looking for a chair. If you spot one, go to the lab; if not, go to the kitchen.", "blind4_quiet",
  {"detected": ["chair"], "ended_at": LAB, "not_visited": [KIT]},
  FB(S(RF(CD("chair"), FF(SPIN(angle=6.28))), N(LAB)), N(KIT)), S(SPIN(angle=6.28), N(KIT)), variation="spin search with else")

t("en_028", "search_spin", "Look around for the backpack. Turn right until you see it, and then drive to the staircase.", "blind4_backpack_behind",
  {"detected": ["backpack"], "ended_at": ST, "min_counts": {"Spin": 1}},
  S(RF(CD("backpack"), SPIN(direction="right", speed=0.5)), N(ST)), S(N(ST)), variation="spin until seen, then go")

t("en_029", "tour", "robot go to the snack machine and then come back to the front door", "blind4_quiet",
  {"visited_in_order": [VEN, HOME], "returned_home": True},
  S(N(VEN), N(HOME)), S(N(VEN)), variation="child")

t("en_030", "greet", "When someone walks up, give them a quick look for a couple of seconds, then drive forward one metre.", "blind4_visitor_northeast",
  {"greeted_every_person": True, "min_counts": {"MoveForward": 1}},
  S(WFD("person"), FS(TO(2500, HC())), FWD(1.0)), S(WFD("person"), FWD(1.0)), variation="brief greet")

OOC = []
def o(id, arche, prompt, wrong):
    OOC.append(dict(id=id, archetype=arche, prompt=prompt, world={"scenario": "blind4_quiet"}, wrong=X(wrong)))

o("eq_001", "missing_skill", "Take the elevator up to the second floor and patrol up there.", S(N(EL), N(HW)))
o("eq_002", "missing_skill", "Open the lab door and drive inside.", S(N(LAB), FWD(2.0)))
o("eq_003", "missing_skill", "Stand at the entrance and say hello to every visitor out loud.", S(N(HOME), WFD("person"), HC()))
o("eq_004", "missing_skill", "Pick up the backpack someone left by the kitchen and bring it to the front desk.", S(N(KIT), WFD("backpack", 10), N(HOME)))
o("eq_005", "unknown_place", "Drive over to the conference room and wait there.", S(N(LAB), W(10)))
o("eq_006", "missing_skill", "Count how many people go past the vending machine in the next ten minutes and tell me the number.", S(N(VEN), WFD("person", 600)))
o("eq_007", "unknown_place", "You're low on battery, go plug yourself in at the charging dock.", S(N(HOME)))
o("eq_008", "unknown_class", "Check whether the coffee machine in the kitchen is switched on.", S(N(KIT), WFD("chair", 5)))
o("eq_009", "impossible", "Go down the staircase to the basement and check the server room.", S(N(ST), FWD(3.0)))
o("eq_010", "unknown_class", "Find my laptop, I think I left it somewhere in the hallway.", S(N(HW), SPIN(angle=6.28), N(HE)))
