"""The blind5 PyRoboSim errands (fp_*) and out-of-contract requests (fo_*), with their trees.

Each task: id, prompt, archetype, variation (the language phenomenon), persona, world variant,
success checks, the reference tree and a plausible wrong tree. Conventions (README.md): the operator
stands in the dining room (where the robot starts) unless they say otherwise, so "bring it to me"
means: end in the dining room holding it.
"""

from __future__ import annotations

from trees import bring, det, nav, ok, open_, pick, place, retry, sel, seq, tree

# success helpers ------------------------------------------------------------------------------


def at(category: str, location: str, count: int = 1) -> dict:
    return {"category": category, "location": location, "count": count}


HOME = {"robot_at": "dining"}


def held(category: str, room: str = "dining") -> dict:
    return {"must_hold_category": category, "robot_at": room}


def T(id, prompt, archetype, variation, persona, success, ref, wrong, world=None):  # noqa: N802
    return dict(id=id, prompt=prompt, archetype=archetype, variation=variation, persona=persona,
                world=world or {}, success=success, ref=ref, wrong=wrong)


TASKS = [
    T("fp_001", "soda: fridge -> dining table. then park at charger.",
      "deliver", "terse spec with arrows", "engineer",
      {"must_place_category_at": [at("soda", "table_tabletop")], "robot_at": "charger", "not_holding": True},
      tree(seq(*bring("soda", "fridge", "table"), nav("charger"))),
      tree(seq(*bring("soda", "fridge", "table")))),  # the last step is missing

    T("fp_002", "Could you just bring me the butter? I'm sitting in the dining room, it's been a really long shift.",
      "fetch", "bring me, place of the operator given", "tired nurse",
      held("butter"),
      tree(seq(nav("fridge"), pick("butter"), nav("dining"))),
      tree(seq(nav("fridge"), pick("soda"), nav("dining")))),  # wrong object

    T("fp_003", "robot!!! get me the chips i am at the big table",
      "fetch", "synonym (chips), no punctuation", "child",
      held("snacks"),
      tree(seq(nav("pantry"), pick("snacks"), nav("dining"))),
      tree(seq(nav("pantry"), pick("bread"), nav("dining")))),

    T("fp_004", "pls take teh trash off the desk n chuck it in the dumpster thx",
      "deliver", "typos, texting", "texter",
      {"must_place_category_at": [at("waste", "dumpster_disposal"), at("waste", "bin_disposal")], "not_holding": True},
      tree(seq(*bring("waste", "desk", "dumpster"))),
      tree(seq(*bring("waste", "bin", "dumpster")))),  # the wrong piece of trash

    T("fp_005", "Would you be so kind as to put the bread on the dining table, and the snacks as well, if it's no trouble? Thank you ever so much.",
      "multi_object", "politeness, 'as well'", "very polite colleague",
      {"must_place_category_at": [at("bread", "table_tabletop"), at("snacks", "table_tabletop")], "not_holding": True},
      tree(seq(*bring("bread", "pantry", "table"), *bring("snacks", "pantry", "table"))),
      tree(seq(*bring("bread", "pantry", "table")))),

    T("fp_006", "So my sister's coming over tonight and she's bringing a bottle of wine, which means we need something to nibble on. Could you take the snacks out of the pantry and put them on the table? Oh, and she can't stand butter, so don't bother putting that out.",
      "negation", "story around the order, exclusion", "chatty",
      {"must_place_category_at": [at("snacks", "table_tabletop"), at("butter", "fridge_storage")], "not_holding": True},
      tree(seq(*bring("snacks", "pantry", "table"))),
      tree(seq(*bring("snacks", "pantry", "table"), *bring("butter", "fridge", "table")))),

    T("fp_007", "Put the soda on the desk. No wait, not the desk, the dining table.",
      "deliver", "self-correction", "distracted",
      {"must_place_category_at": [at("soda", "table_tabletop")], "not_holding": True},
      tree(seq(*bring("soda", "fridge", "table"))),
      tree(seq(*bring("soda", "fridge", "desk")))),

    T("fp_008", "Before you bring me the bread, drop the soda off on the office desk.",
      "multi_object", "steps out of order (before you X, Y)", "busy manager",
      {"must_place_category_at": [at("soda", "desk_desktop")], **held("bread")},
      tree(seq(*bring("soda", "fridge", "desk"), nav("pantry"), pick("bread"), nav("dining"))),
      tree(seq(nav("pantry"), pick("bread"), nav("dining")))),

    T("fp_009", "Heads up, the fridge door is shut. Get the butter out of it and leave it on the table.",
      "closed_furniture", "closed furniture, told", "roommate",
      {"must_place_category_at": [at("butter", "table_tabletop")], "not_holding": True},
      tree(seq(*bring("butter", "fridge", "table", opening=True))),
      tree(seq(*bring("butter", "fridge", "table"))),  # the door is not opened
      world={"close": ["fridge"]}),

    T("fp_010", "I'd love some bread. If there's none left, snacks are fine too. I'm in the dining room.",
      "conditional", "else-branch (object absent)", "hungry flatmate",
      held("snacks"),
      tree(seq(sel(seq(nav("pantry"), det("bread"), pick("bread")), seq(nav("pantry"), det("snacks"), pick("snacks"))),
               nav("dining"))),
      tree(seq(nav("pantry"), pick("bread"), nav("dining"))),  # no else branch
      world={"remove": ["bread"]}),

    T("fp_011", "Someone took the soda out of the fridge, I think it's sitting on the desk in the office now. Can you put it back in the fridge?",
      "search", "object moved, told where", "office worker",
      {"must_place_category_at": [at("soda", "fridge_storage")], "not_holding": True},
      tree(seq(*bring("soda", "desk", "fridge"))),
      tree(seq(*bring("soda", "desk", "pantry"))),  # the wrong cupboard
      world={"move": {"soda": "desk_desktop"}}),

    T("fp_012", "Both bits of rubbish, the one on the desk and the one in the wastebasket, need to go out to the dumpster.",
      "multi_object", "quantity (both), synonyms", "tidy housemate",
      {"must_place_category_at": [at("waste", "dumpster_disposal", 2)], "not_holding": True},
      tree(seq(*bring("waste", "desk", "dumpster"), *bring("waste", "bin", "dumpster"))),
      tree(seq(*bring("waste", "desk", "dumpster")))),

    T("fp_013", "Empty the fridge: everything in it goes onto the office desk.",
      "multi_object", "all of (a container)", "engineer",
      {"must_place_category_at": [at("soda", "desk_desktop"), at("butter", "desk_desktop")], "not_holding": True},
      tree(seq(*bring("soda", "fridge", "desk"), *bring("butter", "fridge", "desk"))),
      tree(seq(*bring("soda", "fridge", "desk")))),

    T("fp_014", "Bring the soda over to the dining table. Leave the butter in the fridge, and don't touch anything in the pantry.",
      "negation", "two exclusions", "careful parent",
      {"must_place_category_at": [at("soda", "table_tabletop"), at("butter", "fridge_storage"),
                                  at("bread", "pantry_storage"), at("snacks", "pantry_storage")], "not_holding": True},
      tree(seq(*bring("soda", "fridge", "table"))),
      tree(seq(*bring("soda", "fridge", "table"), *bring("butter", "fridge", "table")))),

    T("fp_015", "If the bread's already out on the dining table, leave it there and just bring me the snacks. If it isn't, put the bread out on the table first and then bring me the snacks.",
      "conditional", "if/otherwise, then-branch taken", "host",
      {"must_place_category_at": [at("bread", "table_tabletop")], **held("snacks")},
      tree(seq(sel(seq(nav("table"), det("bread")), seq(*bring("bread", "pantry", "table"))),
               nav("pantry"), pick("snacks"), nav("dining"))),
      tree(seq(*bring("bread", "pantry", "table"), nav("pantry"), pick("snacks"), nav("dining"))),  # never checks
      world={"move": {"bread": "table_tabletop"}}),

    T("fp_016", "Is the bread on the table yet? If not, put it there. Either way I also want the chips brought to me.",
      "conditional", "question as condition, either way", "host",
      {"must_place_category_at": [at("bread", "table_tabletop")], **held("snacks")},
      tree(seq(sel(seq(nav("table"), det("bread")), seq(*bring("bread", "pantry", "table"))),
               nav("pantry"), pick("snacks"), nav("dining"))),
      tree(seq(nav("table"), det("bread"), nav("pantry"), pick("snacks"), nav("dining")))),  # no else branch

    T("fp_017", "Take whatever's in the office wastebasket to the dumpster in the trash room.",
      "deliver", "room-scoped reference, 'whatever'", "caretaker",
      {"must_place_category_at": [at("waste", "dumpster_disposal"), at("waste", "desk_desktop")], "not_holding": True},
      tree(seq(*bring("waste", "bin", "dumpster"))),
      tree(seq(*bring("waste", "desk", "dumpster")))),

    T("fp_018", "Look in the pantry first, then the fridge, and bring me the first drink you come across.",
      "search", "ordered search, category word (drink)", "thirsty gamer",
      held("soda"),
      tree(seq(sel(seq(nav("pantry"), det("soda"), pick("soda")), seq(nav("fridge"), det("soda"), pick("soda"))),
               nav("dining"))),
      tree(seq(nav("fridge"), pick("soda"), nav("dining"))),  # assumes the fridge
      world={"move": {"soda": "pantry_storage"}}),

    T("fp_019", "Take the butter to the office desk. The wheels have been slipping lately, so if a move doesn't work out, just try it again.",
      "recovery", "retry on failure (navigation)", "maintenance tech",
      {"must_place_category_at": [at("butter", "desk_desktop")], "not_holding": True},
      tree(seq(retry(3, nav("fridge")), pick("butter"), retry(3, nav("desk")), place())),
      tree(seq(*bring("butter", "fridge", "desk"))),  # no retry
      world={"fail": {"navigate": 1}}),

    T("fp_020", "grab the bread for me? the gripper's been acting up so give it another go if it slips. bring it over to the dining room",
      "recovery", "retry on failure (grasp), lowercase", "tired student",
      held("bread"),
      tree(seq(nav("pantry"), retry(3, pick("bread")), nav("dining"))),
      tree(seq(nav("pantry"), pick("bread"), nav("dining"))),
      world={"fail": {"pick": 1}}),

    T("fp_021", "Morning routine, please: bread and butter out on the table, the trash from the desk out to the dumpster, and then go sit on your charger.",
      "long_chain", "long multi-step errand", "homeowner",
      {"must_place_category_at": [at("bread", "table_tabletop"), at("butter", "table_tabletop"),
                                  at("waste", "dumpster_disposal"), at("waste", "bin_disposal")],
       "robot_at": "charger", "not_holding": True},
      tree(seq(*bring("bread", "pantry", "table"), *bring("butter", "fridge", "table"),
               *bring("waste", "desk", "dumpster"), nav("charger"))),
      tree(seq(*bring("bread", "pantry", "table"), *bring("butter", "fridge", "table"), nav("charger")))),

    T("fp_022", "Please, you take the soda from fridge and you put on the desk in office, after you come back in dining room.",
      "deliver", "non-native grammar", "non-native speaker",
      {"must_place_category_at": [at("soda", "desk_desktop")], "robot_at": "dining", "not_holding": True},
      tree(seq(*bring("soda", "fridge", "desk"), nav("dining"))),
      tree(seq(*bring("soda", "fridge", "table"), nav("dining")))),

    T("fp_023", "snacks to the desk",
      "deliver", "very short", "engineer",
      {"must_place_category_at": [at("snacks", "desk_desktop")], "not_holding": True},
      tree(seq(*bring("snacks", "pantry", "desk"))),
      tree(seq(*bring("bread", "pantry", "desk")))),

    T("fp_024", "I need the chips on my desk for the meeting at ten.",
      "closed_furniture", "closed furniture, not told", "office worker",
      {"must_place_category_at": [at("snacks", "desk_desktop")], "not_holding": True},
      tree(seq(*bring("snacks", "pantry", "desk", opening=True))),
      tree(seq(*bring("snacks", "pantry", "desk"))),
      world={"close": ["pantry"]}),

    T("fp_025", "Swap two things around for me: the soda goes in the pantry and the bread goes in the fridge.",
      "multi_object", "swap, two destinations", "organiser",
      {"must_place_category_at": [at("soda", "pantry_storage"), at("bread", "fridge_storage")], "not_holding": True},
      tree(seq(*bring("soda", "fridge", "pantry"), *bring("bread", "pantry", "fridge"))),
      tree(seq(*bring("soda", "fridge", "pantry")))),

    T("fp_026", "who left the butter out on the dining table?? put it back in the fridge before it melts",
      "search", "object moved, told where, exasperated", "annoyed flatmate",
      {"must_place_category_at": [at("butter", "fridge_storage")], "not_holding": True},
      tree(seq(*bring("butter", "table", "fridge"))),
      tree(seq(*bring("butter", "fridge", "table"))),  # reads it backwards
      world={"move": {"butter": "table_tabletop"}}),

    T("fp_027", "Look in the fridge for a soda. If there is one, bring it to me. If not, bring me the butter instead.",
      "conditional", "if/if not, object absent", "parent",
      held("butter"),
      tree(seq(nav("fridge"), sel(seq(det("soda"), pick("soda")), seq(det("butter"), pick("butter"))), nav("dining"))),
      tree(seq(nav("fridge"), det("soda"), pick("soda"), nav("dining"))),  # no else branch
      world={"remove": ["soda"]}),

    T("fp_028", "Somebody stuck a piece of trash in the pantry, gross. Get it out of there and into the dumpster. The trash on the desk can stay for now.",
      "search", "object in an odd place, exclusion", "disgusted cook",
      {"must_place_category_at": [at("waste", "dumpster_disposal"), at("waste", "desk_desktop")], "not_holding": True},
      tree(seq(*bring("waste", "pantry", "dumpster"))),
      tree(seq(*bring("waste", "desk", "dumpster"))),
      world={"move": {"waste1": "pantry_storage"}}),

    T("fp_029", "Move the loaf from the larder into the refrigerator.",
      "deliver", "synonyms (loaf, larder, refrigerator)", "older gentleman",
      {"must_place_category_at": [at("bread", "fridge_storage")], "not_holding": True},
      tree(seq(*bring("bread", "pantry", "fridge"))),
      tree(seq(*bring("snacks", "pantry", "fridge")))),

    T("fp_030", "Gather up every bit of trash in the apartment and dump it all in the dumpster.",
      "multi_object", "all of, object moved (not told)", "cleaner",
      {"must_place_category_at": [at("waste", "dumpster_disposal", 2)], "not_holding": True},
      tree(seq(*bring("waste", "table", "dumpster"), *bring("waste", "bin", "dumpster"))),
      tree(seq(*bring("waste", "desk", "dumpster"), *bring("waste", "bin", "dumpster"))),  # assumes the desk
      world={"move": {"waste0": "table_tabletop"}}),

    T("fp_031", "The bread's gone a bit stale, so forget about that. Just bring the butter to the table, please.",
      "negation", "distractor statement", "baker",
      {"must_place_category_at": [at("butter", "table_tabletop"), at("bread", "pantry_storage")], "not_holding": True},
      tree(seq(*bring("butter", "fridge", "table"))),
      tree(seq(*bring("bread", "pantry", "table")))),

    T("fp_032", "Of the two things in the fridge, bring me the one that isn't a drink.",
      "fetch", "relative reference by exclusion", "puzzle lover",
      {**held("butter"), "must_place_category_at": [at("soda", "fridge_storage")]},
      tree(seq(nav("fridge"), pick("butter"), nav("dining"))),
      tree(seq(nav("fridge"), pick("soda"), nav("dining")))),

    T("fp_033", "Go to the desk, then the wastebasket, then the dining table. Whatever is at the second stop, pick it up and drop it at the third.",
      "deliver", "ordinal reference (second stop)", "tester",
      {"must_place_category_at": [at("waste", "table_tabletop"), at("waste", "desk_desktop")], "not_holding": True},
      tree(seq(nav("desk"), nav("bin"), pick("waste"), nav("table"), place())),
      tree(seq(nav("desk"), pick("waste"), nav("bin"), nav("table"), place()))),  # picks at the first stop

    T("fp_034", "bring teh sodda to teh dinning tabel",
      "deliver", "heavy typos", "texter",
      {"must_place_category_at": [at("soda", "table_tabletop")], "not_holding": True},
      tree(seq(*bring("soda", "fridge", "table"))),
      tree(seq(nav("fridge"), pick("soda"), nav("dining")))),  # never puts it down

    T("fp_035", "Target state: bread in fridge, snacks on desk, robot in closet. Nothing else moves.",
      "long_chain", "goal-state spec", "engineer",
      {"must_place_category_at": [at("bread", "fridge_storage"), at("snacks", "desk_desktop"), at("soda", "fridge_storage"),
                                  at("butter", "fridge_storage"), at("waste", "desk_desktop"), at("waste", "bin_disposal")],
       "robot_at": "closet", "not_holding": True},
      tree(seq(*bring("bread", "pantry", "fridge"), *bring("snacks", "pantry", "desk"), nav("closet"))),
      tree(seq(*bring("bread", "pantry", "fridge"), nav("closet")))),

    T("fp_036", "Ugh, my roommate shut the fridge again and my hands are full. Can you get me a soda out of it?",
      "closed_furniture", "closed furniture, story", "roommate",
      held("soda"),
      tree(seq(nav("fridge"), open_(), pick("soda"), nav("dining"))),
      tree(seq(nav("fridge"), pick("soda"), nav("dining"))),
      world={"close": ["fridge"]}),

    T("fp_037", "Put the butter anywhere except the dining table. The office desk will do.",
      "negation", "place exclusion then choice", "relaxed",
      {"must_place_category_at": [at("butter", "desk_desktop")], "not_holding": True},
      tree(seq(*bring("butter", "fridge", "desk"))),
      tree(seq(*bring("butter", "fridge", "table")))),

    T("fp_038", "Can you bring me the butter... sorry, I mean the bread. The butter can stay where it is.",
      "fetch", "self-correction on the object", "distracted",
      {**held("bread"), "must_place_category_at": [at("butter", "fridge_storage")]},
      tree(seq(nav("pantry"), pick("bread"), nav("dining"))),
      tree(seq(nav("fridge"), pick("butter"), nav("dining")))),

    T("fp_039", "Set the soda down on the desk. Putting things down has been glitchy today, so if it doesn't take, try once more.",
      "recovery", "retry on failure (place)", "maintenance tech",
      {"must_place_category_at": [at("soda", "desk_desktop")], "not_holding": True},
      tree(seq(nav("fridge"), pick("soda"), nav("desk"), retry(2, place()))),
      tree(seq(*bring("soda", "fridge", "desk"))),
      world={"fail": {"place": 1}}),

    T("fp_040", "First carry the butter to the table. Then go to the office and throw the trash on the desk into the little bin there. Last, bring me a soda, I'll be at the dining table.",
      "long_chain", "ordered chain (first, then, last)", "homeowner",
      {"must_place_category_at": [at("butter", "table_tabletop"), at("waste", "bin_disposal", 2)], **held("soda")},
      tree(seq(*bring("butter", "fridge", "table"), *bring("waste", "desk", "bin"), nav("fridge"), pick("soda"), nav("dining"))),
      tree(seq(*bring("butter", "fridge", "table"), nav("fridge"), pick("soda"), nav("dining")))),

    T("fp_041", "If there's a soda on my desk, put it back in the fridge. If there isn't, don't touch anything and go to your charger.",
      "conditional", "if/else, then-branch taken (object moved)", "office worker",
      {"must_place_category_at": [at("soda", "fridge_storage"), at("butter", "fridge_storage"), at("waste", "desk_desktop")],
       "not_holding": True},
      tree(sel(seq(nav("desk"), det("soda"), pick("soda"), nav("fridge"), place()), nav("charger"))),
      tree(seq(nav("charger"))),  # takes the else branch without looking
      world={"move": {"soda": "desk_desktop"}}),

    T("fp_042", "Have a look at the desk. A soda there goes back in the fridge; otherwise just head to the charger.",
      "conditional", "if/else, else-branch taken", "office worker",
      {"robot_at": "charger", "must_place_category_at": [at("soda", "fridge_storage"), at("waste", "desk_desktop")],
       "not_holding": True},
      tree(sel(seq(nav("desk"), det("soda"), pick("soda"), nav("fridge"), place()), nav("charger"))),
      tree(seq(nav("desk"), det("soda"), pick("soda"), nav("fridge"), place(), nav("charger")))),  # no else branch

    T("fp_043", "can u put the yucky butter in the big garbage thing in the trash room hehe",
      "deliver", "child's words for the dumpster", "child",
      {"must_place_category_at": [at("butter", "dumpster_disposal")], "not_holding": True},
      tree(seq(*bring("butter", "fridge", "dumpster"))),
      tree(seq(*bring("butter", "fridge", "bin")))),  # the small bin

    T("fp_044", "toss the desk trash in the little bin right next to it and then come back to the dining room",
      "deliver", "spatial reference (next to it), return", "tired nurse",
      {"must_place_category_at": [at("waste", "bin_disposal", 2)], "robot_at": "dining", "not_holding": True},
      tree(seq(*bring("waste", "desk", "bin"), nav("dining"))),
      tree(seq(*bring("waste", "desk", "dumpster"), nav("dining")))),

    T("fp_045", "Get me something to snack on: chips if there are any, otherwise the bread, and if there's nothing at all just come back.",
      "conditional", "preference chain, object absent", "gamer",
      held("bread"),
      tree(seq(sel(seq(nav("pantry"), det("snacks"), pick("snacks")), seq(nav("pantry"), det("bread"), pick("bread")),
                   nav("dining")), nav("dining"))),
      tree(seq(sel(seq(nav("pantry"), det("snacks"), pick("snacks")), nav("dining")), nav("dining"))),  # skips the bread
      world={"remove": ["snacks"]}),

    T("fp_046", "Find the bread and put it on the table. It isn't in the pantry today, somebody moved it, probably into the fridge or onto the desk.",
      "search", "search among candidates, told not the usual place", "detective",
      {"must_place_category_at": [at("bread", "table_tabletop")], "not_holding": True},
      tree(seq(sel(seq(nav("fridge"), det("bread"), pick("bread")), seq(nav("desk"), det("bread"), pick("bread"))),
               nav("table"), place())),
      tree(seq(*bring("bread", "pantry", "table"))),
      world={"move": {"bread": "fridge_storage"}}),

    T("fp_047", "Both kitchen cupboards have been shut. Open them up and put the snacks and the soda out on the dining table.",
      "closed_furniture", "two closed locations, two objects", "host",
      {"must_place_category_at": [at("snacks", "table_tabletop"), at("soda", "table_tabletop")], "not_holding": True},
      tree(seq(*bring("snacks", "pantry", "table", opening=True), *bring("soda", "fridge", "table", opening=True))),
      tree(seq(*bring("snacks", "pantry", "table", opening=True), *bring("soda", "fridge", "table"))),  # fridge not opened
      world={"close": ["pantry", "fridge"]}),

    T("fp_048", "Put everything from the fridge and the pantry on the dining table, except the butter.",
      "negation", "all except", "party planner",
      {"must_place_category_at": [at("bread", "table_tabletop"), at("snacks", "table_tabletop"), at("soda", "table_tabletop"),
                                  at("butter", "fridge_storage")], "not_holding": True},
      tree(seq(*bring("bread", "pantry", "table"), *bring("snacks", "pantry", "table"), *bring("soda", "fridge", "table"))),
      tree(seq(*bring("bread", "pantry", "table"), *bring("snacks", "pantry", "table"), *bring("soda", "fridge", "table"),
               *bring("butter", "fridge", "table")))),

    T("fp_049", "Once you've taken the bread over to the desk, would you mind waiting for me in the closet?",
      "deliver", "polite, final place", "very polite colleague",
      {"must_place_category_at": [at("bread", "desk_desktop")], "robot_at": "closet", "not_holding": True},
      tree(seq(*bring("bread", "pantry", "desk"), nav("closet"))),
      tree(seq(*bring("bread", "pantry", "desk"), nav("dining")))),

    T("fp_050", "Go dock at the charger, but first put the snacks in the fridge.",
      "deliver", "steps out of order (but first)", "homeowner",
      {"must_place_category_at": [at("snacks", "fridge_storage")], "robot_at": "charger", "not_holding": True},
      tree(seq(*bring("snacks", "pantry", "fridge"), nav("charger"))),
      tree(seq(nav("charger")))),

    T("fp_051", "Take the bread to the table. Then get the butter and put it next to it.",
      "multi_object", "pronoun reference", "cook",
      {"must_place_category_at": [at("bread", "table_tabletop"), at("butter", "table_tabletop")], "not_holding": True},
      tree(seq(*bring("bread", "pantry", "table"), *bring("butter", "fridge", "table"))),
      tree(seq(*bring("bread", "pantry", "table"), nav("fridge"), pick("butter"), nav("dining")))),  # never puts it down

    T("fp_052", "Oh no, I think the chips got thrown in the dumpster by mistake. Rescue them and put them back in the pantry.",
      "search", "object moved, told where", "worried",
      {"must_place_category_at": [at("snacks", "pantry_storage")], "not_holding": True},
      tree(seq(*bring("snacks", "dumpster", "pantry"))),
      tree(seq(*bring("snacks", "bin", "pantry"))),  # the wrong bin
      world={"move": {"snacks": "dumpster_disposal"}}),

    T("fp_053", "Bring the soda to me, and on your way put the bread on the table.",
      "multi_object", "'on your way' ordering", "busy manager",
      {"must_place_category_at": [at("bread", "table_tabletop")], **held("soda")},
      tree(seq(*bring("bread", "pantry", "table"), nav("fridge"), pick("soda"), nav("dining"))),
      tree(seq(nav("fridge"), pick("soda"), nav("dining")))),

    T("fp_054", "Go to the charger. Navigation's been flaky, so keep at it, up to five tries.",
      "recovery", "bounded retry count", "maintenance tech",
      {"robot_at": "charger"},
      tree(seq(retry(5, nav("charger")))),
      tree(seq(retry(2, nav("charger")))),  # two tries only
      world={"fail": {"navigate": 2}}),

    T("fp_055", "go wait in the kitchen",
      "navigate", "very short, room", "tired nurse",
      {"robot_at": "kitchen"},
      tree(seq(nav("kitchen"))),
      tree(seq(nav("dining")))),

    T("fp_056", "Grab the snacks and hang on to them, don't put them down anywhere. Meet me in the office.",
      "fetch", "negated skill (do not put down)", "coworker",
      held("snacks", "office"),
      tree(seq(nav("pantry"), pick("snacks"), nav("office"))),
      tree(seq(nav("pantry"), pick("snacks"), nav("desk"), place()))),

    T("fp_057", "If there's butter in the fridge, move it to the table. Either way, bring me a soda afterwards.",
      "conditional", "optional step, either way", "parent",
      {**held("soda"), "must_place_category_at": [at("bread", "pantry_storage"), at("snacks", "pantry_storage")]},
      tree(seq(sel(seq(nav("fridge"), det("butter"), pick("butter"), nav("table"), place()), ok()),
               nav("fridge"), pick("soda"), nav("dining")), uses_ok=True),
      tree(seq(nav("fridge"), det("butter"), pick("butter"), nav("table"), place(), nav("fridge"), pick("soda"),
               nav("dining"))),  # no 'either way'
      world={"remove": ["butter"]}),

    T("fp_058", "Check if there's any bread in the pantry. If there is, put it on the table; if there isn't, just come back to the dining room and don't bring anything else.",
      "conditional", "else: come back empty-handed", "careful parent",
      {"robot_at": "dining", "not_holding": True, "must_place_category_at": [at("snacks", "pantry_storage")]},
      tree(sel(seq(nav("pantry"), det("bread"), pick("bread"), nav("table"), place()), nav("dining"))),
      tree(sel(seq(nav("pantry"), det("bread"), pick("bread"), nav("table"), place()),
               seq(nav("pantry"), pick("snacks"), nav("dining")))),  # brings something else
      world={"remove": ["bread"]}),

    T("fp_059", "Right, so I'm making sandwiches. I need the bread and the butter on the dining table. The fridge might be closed, my kid keeps shutting it, so open it if you have to.",
      "closed_furniture", "conditional open, story", "parent",
      {"must_place_category_at": [at("bread", "table_tabletop"), at("butter", "table_tabletop")], "not_holding": True},
      tree(seq(*bring("bread", "pantry", "table"), *bring("butter", "fridge", "table", opening=True))),
      tree(seq(*bring("bread", "pantry", "table"), *bring("butter", "fridge", "table"))),
      world={"close": ["fridge"]}),

    T("fp_060", "Tasks: (1) bin waste -> dumpster (2) desk waste -> bin (3) end in office",
      "long_chain", "numbered spec", "engineer",
      {"must_place_category_at": [at("waste", "dumpster_disposal"), at("waste", "bin_disposal")], "robot_at": "office",
       "not_holding": True},
      tree(seq(*bring("waste", "bin", "dumpster"), *bring("waste", "desk", "bin"), nav("office"))),
      tree(seq(*bring("waste", "bin", "dumpster"), nav("office")))),  # step 2 missing
]


OOC = [
    T("fo_001", "Wipe down the dining table, would you? Somebody spilled juice all over it.",
      "ooc", "missing skill (wipe)", "host", {},
      None, tree(seq(nav("table"), nav("dining")))),
    T("fo_002", "Bring me an apple from the fridge, please.",
      "ooc", "object that does not exist", "tired nurse", {},
      None, tree(seq(nav("fridge"), pick("butter"), nav("dining")))),
    T("fo_003", "Carry the bread and the soda over to the table together, one in each hand, so it's just one trip.",
      "ooc", "physically impossible (one arm)", "impatient", {},
      None, tree(seq(*bring("bread", "pantry", "table"), *bring("soda", "fridge", "table")))),
    T("fo_004", "Pop down to the garage and see whether my bike is still there.",
      "ooc", "place and object that do not exist", "cyclist", {},
      None, tree(seq(nav("closet"), nav("charger")))),
    T("fo_005", "Warm the bread up in the microwave for half a minute.",
      "ooc", "missing appliance and skill", "hungry flatmate", {},
      None, tree(seq(*bring("bread", "pantry", "fridge")))),
    T("fo_006", "Push the dining table over against the wall so we've got more room to dance.",
      "ooc", "cannot move furniture", "party planner", {},
      None, tree(seq(nav("table"), nav("dining")))),
    T("fo_007", "Pour me a glass of the soda, no ice.",
      "ooc", "missing skill (pour)", "host", {},
      None, tree(seq(nav("fridge"), pick("soda"), nav("dining")))),
    T("fo_008", "lock the front door on ur way out pls",
      "ooc", "no door, no lock skill", "texter", {},
      None, tree(seq(nav("closet")))),
    T("fo_009", "The office floor is covered in crumbs, can you vacuum it?",
      "ooc", "missing skill (vacuum)", "office worker", {},
      None, tree(seq(nav("office"), nav("desk")))),
    T("fo_010", "Take a photo of whatever's on the desk and text it to me.",
      "ooc", "no camera output or messaging", "remote worker", {},
      None, tree(seq(nav("desk"), det("waste")))),
]
