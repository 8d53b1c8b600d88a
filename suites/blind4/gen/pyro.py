from lib import *

def P(cat, loc, n=1):
    d = {"category": cat, "location": loc}
    if n != 1: d["count"] = n
    return d

T = []
def t(id, arche, prompt, success, ref, wrong, world=None, variation=None):
    T.append(dict(id=id, archetype=arche, variation=variation, prompt=prompt, world=world or {},
                  success=success, ref=ref, wrong=wrong))

t("ep_001", "fetch_place", "nav pantry, pick bread, nav table, place it. end empty-handed.",
  {"must_place_category_at": [P("bread", "table")], "not_holding": True},
  seq(fetch("bread", "pantry", "table")), seq(fetch("bread", "pantry", "desk")), variation="engineer terse")

t("ep_002", "fetch_hold_return", "could you grab me a soda from the fridge and bring it back here? I'm in the dining room, just hang on to it till I take it",
  {"must_hold_category": "soda", "robot_at": "dining"},
  seq(take("soda", "fridge", True), nav("dining")), seq(take("soda", "fridge", True)), variation="tired nurse")

t("ep_003", "fetch_place", "robot can you put the snacks on the table pleeease",
  {"must_place_category_at": [P("snacks", "table")], "not_holding": True},
  seq(fetch("snacks", "pantry", "table")), seq(fetch("bread", "pantry", "table")), variation="child")

t("ep_004", "fetch_place", "Please, you take the butter from fridge and you put it to the desk in the office.",
  {"must_place_category_at": [P("butter", "desk")], "not_holding": True},
  seq(fetch("butter", "fridge", "desk", True)), seq(fetch("butter", "fridge", "table", True)), variation="non-native")

t("ep_005", "fetch_place", "take the trash off the desk n throw it in the dumpster thx",
  {"must_place_category_at": [P("waste", "dumpster"), P("waste", "bin")], "not_holding": True},
  seq(fetch("waste", "desk", "dumpster")), seq(fetch("waste", "bin", "dumpster")), variation="texting")

t("ep_006", "fetch_place", "Bring the bread to the table. No wait, sorry, put it on the desk in the office instead.",
  {"must_place_category_at": [P("bread", "desk")], "not_holding": True},
  seq(fetch("bread", "pantry", "desk")), seq(fetch("bread", "pantry", "table")), variation="self-correction")

t("ep_007", "fetch_place", "Morning! Hope the charging went well overnight. When you get a sec, could you move the soda from the fridge over to the dining table? Thanks a lot, you're a star.",
  {"must_place_category_at": [P("soda", "table")], "not_holding": True},
  seq(fetch("soda", "fridge", "table", True)), seq(take("soda", "fridge", True), nav("dining")), variation="polite small talk")

t("ep_008", "multi_fetch", "Put both the soda and the butter on the table.",
  {"must_place_category_at": [P("soda", "table"), P("butter", "table")], "not_holding": True},
  seq(fetch("soda", "fridge", "table", True), fetch("butter", "fridge", "table", True)),
  seq(fetch("soda", "fridge", "table", True)), variation="both")

t("ep_009", "multi_fetch", "Get all the trash into the dumpster.",
  {"must_place_category_at": [P("waste", "dumpster", 2)], "not_holding": True},
  seq(fetch("waste", "desk", "dumpster"), fetch("waste", "bin", "dumpster")),
  seq(fetch("waste", "desk", "dumpster")), variation="all")

t("ep_010", "fetch_place_return", "Grab the snacks from the pantry. Take them to the office and leave them on the desk, then come back to the dining room.",
  {"must_place_category_at": [P("snacks", "desk")], "not_holding": True, "robot_at": "dining"},
  seq(fetch("snacks", "pantry", "desk"), nav("dining")), seq(fetch("snacks", "pantry", "desk")), variation="pronoun them")

t("ep_011", "conditional_else", "If there's a soda in the fridge, bring it to the table. If not, bring the snacks from the pantry instead.",
  {"must_place_category_at": [P("snacks", "table")], "not_holding": True},
  sel(seq(fetch("soda", "fridge", "table", True)), seq(fetch("snacks", "pantry", "table"))),
  seq(fetch("soda", "fridge", "table", True)), world={"remove": ["soda"]}, variation="else branch taken")

t("ep_012", "conditional_else", "Check the fridge for butter. If it's there put it on the desk, otherwise just come back to me in the dining room.",
  {"robot_at": "dining", "not_holding": True, "must_place_category_at": [P("soda", "fridge")]},
  sel(seq(fetch("butter", "fridge", "desk", True)), nav("dining")),
  seq(fetch("butter", "fridge", "desk", True)), world={"remove": ["butter"]}, variation="else branch: return")

t("ep_013", "closed_unmentioned", "bring the butter to the table please",
  {"must_place_category_at": [P("butter", "table")], "not_holding": True},
  seq(fetch("butter", "fridge", "table", True)), seq(fetch("butter", "fridge", "table", False)),
  world={"close": ["fridge"]}, variation="fridge closed, not mentioned")

t("ep_014", "multi_fetch", "I need the bread and the snacks on the table, both of them.",
  {"must_place_category_at": [P("bread", "table"), P("snacks", "table")], "not_holding": True},
  seq(fetch("bread", "pantry", "table"), fetch("snacks", "pantry", "table")),
  seq(take("bread", "pantry"), take("snacks", "pantry"), put("table")), variation="gripper must be freed")

t("ep_015", "put_back", "Somebody left the soda out on the dining table again. Can you put it back in the fridge?",
  {"must_place_category_at": [P("soda", "fridge")], "not_holding": True},
  seq(nav("fridge"), open_(), fetch("soda", "table", "fridge")), seq(fetch("soda", "table", "pantry")),
  world={"move": {"soda": "table_tabletop"}}, variation="put back")

t("ep_016", "put_back_closed", "The soda's sitting on the table and the fridge door is shut. Put the soda back in the fridge please.",
  {"must_place_category_at": [P("soda", "fridge")], "not_holding": True},
  seq(nav("fridge"), open_(), fetch("soda", "table", "fridge")), seq(fetch("soda", "table", "fridge"), open_(), place()),
  world={"move": {"soda": "table_tabletop"}, "close": ["fridge"]}, variation="open before picking up")

t("ep_017", "fetch_place_return", "Go put the waste from the desk in the small bin, then come back to where you started.",
  {"must_place_category_at": [P("waste", "bin", 2)], "not_holding": True, "robot_at": "dining"},
  seq(fetch("waste", "desk", "bin"), nav("dining")), seq(fetch("waste", "desk", "bin")), variation="return to start")

t("ep_018", "fetch_place", "Bring the soda from the kitchen to the office desk.",
  {"must_place_category_at": [P("soda", "desk")], "not_holding": True},
  seq(fetch("soda", "fridge", "desk", True)), seq(fetch("soda", "fridge", "bin", True)), variation="room-scoped")

t("ep_019", "fetch_place", "Chuck the rubbish from the desk into the wastebasket.",
  {"must_place_category_at": [P("waste", "bin", 2)], "not_holding": True},
  seq(fetch("waste", "desk", "bin")), seq(fetch("waste", "desk", "dumpster")), variation="synonyms")

t("ep_020", "fetch_place", "Put the crisps on the kitchen table, would you?",
  {"must_place_category_at": [P("snacks", "table")], "not_holding": True},
  seq(fetch("snacks", "pantry", "table")), seq(fetch("snacks", "pantry", "pantry")), variation="synonyms")

t("ep_021", "fetch_place", "Could you bring a cola from the refrigerator to the charging station?",
  {"must_place_category_at": [P("soda", "charger")], "not_holding": True},
  seq(fetch("soda", "fridge", "charger", True)), seq(fetch("soda", "fridge", "table", True)), variation="synonyms")

t("ep_022", "exclusion", "Move the food from the pantry to the table. Not the snacks though, just the bread.",
  {"must_place_category_at": [P("bread", "table"), P("snacks", "pantry")], "not_holding": True},
  seq(fetch("bread", "pantry", "table")), seq(fetch("bread", "pantry", "table"), fetch("snacks", "pantry", "table")),
  variation="negation")

t("ep_023", "exclusion", "Put everything that's in the fridge on the table, except the butter.",
  {"must_place_category_at": [P("soda", "table"), P("butter", "fridge")], "not_holding": True},
  seq(fetch("soda", "fridge", "table", True)), seq(fetch("soda", "fridge", "table", True), fetch("butter", "fridge", "table", True)),
  variation="except")

t("ep_024", "search", "The bread is either in the pantry or in the fridge, I'm not sure which. Find it and put it on the table.",
  {"must_place_category_at": [P("bread", "table")], "not_holding": True},
  seq(sel(seq(take("bread", "pantry", True)), seq(take("bread", "fridge", True))), put("table")),
  seq(fetch("bread", "pantry", "table")), world={"move": {"bread": "fridge_storage"}}, variation="two candidates")

t("ep_025", "ordered", "First take the soda to the desk, second the butter to the desk, and after that go to the charger.",
  {"must_place_category_at": [P("soda", "desk"), P("butter", "desk")], "not_holding": True, "robot_at": "charger"},
  seq(fetch("soda", "fridge", "desk", True), fetch("butter", "fridge", "desk", True), nav("charger")),
  seq(fetch("soda", "fridge", "desk", True), fetch("butter", "fridge", "desk", True)), variation="ordinals")

t("ep_026", "relative", "Take the bread to the table, and then take the other thing in the pantry to the desk.",
  {"must_place_category_at": [P("bread", "table"), P("snacks", "desk")], "not_holding": True},
  seq(fetch("bread", "pantry", "table"), fetch("snacks", "pantry", "desk")),
  seq(fetch("bread", "pantry", "table"), fetch("butter", "fridge", "desk", True)), variation="relative reference")

t("ep_027", "time_limit", "You have one minute to get the bread onto the table. If you can't manage it in that time, forget it and go to your charger.",
  {"must_place_category_at": [P("bread", "table")], "not_holding": True},
  sel(timeout(60, seq(fetch("bread", "pantry", "table"))), nav("charger")),
  sel(timeout(60, seq(fetch("bread", "pantry", "desk"))), nav("charger")), variation="time limit with else")

t("ep_028", "fetch_place", "bring teh buter frm the fridg to the dsk pls",
  {"must_place_category_at": [P("butter", "desk")], "not_holding": True},
  seq(fetch("butter", "fridge", "desk", True)), seq(fetch("soda", "fridge", "desk", True)), variation="typos")

t("ep_029", "fetch_hold_return", "can u go to the kitchen and get the bread and bring it to me. im in the dining room. dont put it down i want to hold it",
  {"must_hold_category": "bread", "robot_at": "dining"},
  seq(take("bread", "pantry"), nav("dining")), seq(fetch("bread", "pantry", "table")), variation="child")

t("ep_030", "engineer", "Sequence: fridge -> open -> detect soda -> pick soda -> table -> place. Then park at the dumpster.",
  {"must_place_category_at": [P("soda", "table")], "not_holding": True, "robot_at": "dumpster"},
  seq(fetch("soda", "fridge", "table", True), nav("dumpster")), seq(fetch("soda", "fridge", "table", True), nav("trash")),
  variation="engineer spec")

t("ep_031", "closed_mentioned", "The pantry is shut. Open it, take the snacks out and put them on the desk.",
  {"must_place_category_at": [P("snacks", "desk")], "not_holding": True},
  seq(fetch("snacks", "pantry", "desk", True)), seq(fetch("snacks", "pantry", "desk", False)),
  world={"close": ["pantry"]}, variation="closed, mentioned")

t("ep_032", "retry", "Take the snacks to the table. If you get stuck on the way somewhere, just try again.",
  {"must_place_category_at": [P("snacks", "table")], "not_holding": True},
  seq(retry(3, nav("pantry")), det("snacks"), pick("snacks"), retry(3, nav("table")), place()),
  seq(fetch("snacks", "pantry", "table")), world={"fail": {"navigate": 1}}, variation="navigation failure")

t("ep_033", "retry", "Pick up the bread from the pantry. The gripper has been flaky lately, so give it up to three tries. Then put the bread on the table.",
  {"must_place_category_at": [P("bread", "table")], "not_holding": True},
  seq(nav("pantry"), det("bread"), retry(3, pick("bread")), put("table")),
  seq(nav("pantry"), det("bread"), retry(2, pick("bread")), put("table")), world={"fail": {"pick": 2}}, variation="three tries")

t("ep_034", "fetch_place_return", "Bring the waste from the bin out to the dumpster and then go back to where you were.",
  {"must_place_category_at": [P("waste", "dumpster"), P("waste", "desk")], "not_holding": True, "robot_at": "dining"},
  seq(fetch("waste", "bin", "dumpster"), nav("dining")), seq(fetch("waste", "bin", "dumpster"), nav("office")),
  variation="back to where you were")

t("ep_035", "fetch_hold_return", "Hi there, sorry to bother you! I'm sitting at the desk in the office. Could you bring me the snacks? Just hold on to them when you get here, I'll take them from you.",
  {"must_hold_category": "snacks", "robot_at": "desk"},
  seq(take("snacks", "pantry"), nav("desk")), seq(fetch("snacks", "pantry", "desk")), variation="polite, hold")

t("ep_036", "put_back", "Someone left the butter on my desk. Put it back in the fridge before it goes off.",
  {"must_place_category_at": [P("butter", "fridge")], "not_holding": True},
  seq(nav("fridge"), open_(), fetch("butter", "desk", "fridge")), seq(fetch("butter", "desk", "table")),
  world={"move": {"butter": "desk_desktop"}}, variation="put back")

t("ep_037", "conditional_else", "If there are any snacks in the pantry, put them on the table; otherwise put the bread there.",
  {"must_place_category_at": [P("bread", "table")], "not_holding": True},
  sel(seq(fetch("snacks", "pantry", "table")), seq(fetch("bread", "pantry", "table"))),
  seq(fetch("snacks", "pantry", "table")), world={"remove": ["snacks"]}, variation="else branch taken")

t("ep_038", "conditional_else", "Look in the fridge. If there's a soda, bring it to the desk. If there isn't, bring the butter instead.",
  {"must_place_category_at": [P("soda", "desk"), P("butter", "fridge")], "not_holding": True},
  sel(seq(fetch("soda", "fridge", "desk", True)), seq(fetch("butter", "fridge", "desk", True))),
  seq(fetch("butter", "fridge", "desk", True)), variation="then branch taken")

t("ep_039", "fetch_place", "Take the trash that's already in the office bin out to the big dumpster. Leave the stuff on the desk.",
  {"must_place_category_at": [P("waste", "dumpster"), P("waste", "desk")], "not_holding": True},
  seq(fetch("waste", "bin", "dumpster")), seq(fetch("waste", "desk", "dumpster")), variation="room-scoped, exclusion")

t("ep_040", "navigate", "Go hang out in the storage closet for now.",
  {"robot_at": "closet", "not_holding": True},
  seq(nav("closet")), seq(nav("trash")), variation="synonym room")

t("ep_041", "navigate", "Done for today. Head back to your dock.",
  {"robot_at": "charger"},
  seq(nav("charger")), seq(nav("dining")), variation="synonym dock")

t("ep_042", "put_back", "Tidy up, please. The bread is lying on the table and the snacks are on my desk; they both belong back in the pantry.",
  {"must_place_category_at": [P("bread", "pantry"), P("snacks", "pantry")], "not_holding": True},
  seq(fetch("bread", "table", "pantry"), fetch("snacks", "desk", "pantry")),
  seq(fetch("bread", "table", "pantry")), world={"move": {"bread": "table_tabletop", "snacks": "desk_desktop"}},
  variation="put back, both, unstated sources")

t("ep_043", "swap", "Put the soda that's on the table into the fridge, and bring the butter out to the table instead.",
  {"must_place_category_at": [P("soda", "fridge"), P("butter", "table")], "not_holding": True},
  seq(fetch("soda", "table", "fridge"), fetch("butter", "fridge", "table", True)),
  seq(fetch("butter", "fridge", "table", True)), world={"move": {"soda": "table_tabletop"}}, variation="swap")

t("ep_044", "fetch_hold_return", "Robot, the bread, you take it from pantry, then to the dining room you go, and you keep it in the hand, not putting down.",
  {"must_hold_category": "bread", "robot_at": "dining"},
  seq(take("bread", "pantry"), nav("dining")), seq(fetch("bread", "pantry", "table")), variation="non-native")

t("ep_045", "multi_fetch", "Bring two things from the fridge to the table.",
  {"must_place_category_at": [P("soda", "table"), P("butter", "table")], "not_holding": True},
  seq(fetch("soda", "fridge", "table", True), fetch("butter", "fridge", "table", True)),
  seq(fetch("soda", "fridge", "table", True), nav("fridge"), det("soda")), variation="quantity two")

t("ep_046", "exclusion", "Put the bread somewhere else in the kitchen, anywhere but the pantry.",
  {"must_place_category_at": [P("bread", "fridge")], "not_holding": True},
  seq(nav("fridge"), open_(), fetch("bread", "pantry", "fridge")), seq(fetch("bread", "pantry", "table")),
  variation="exclusion by room")

t("ep_047", "search", "Find the snacks. Check the pantry first, then the table, and put them on the desk once you've got them.",
  {"must_place_category_at": [P("snacks", "desk")], "not_holding": True},
  seq(sel(seq(take("snacks", "pantry", True)), seq(take("snacks", "table"))), put("desk")),
  seq(fetch("snacks", "pantry", "desk")), world={"move": {"snacks": "table_tabletop"}}, variation="ordered search")

t("ep_048", "search", "I've lost the butter. Look in the fridge, then on the table, then at the charger. When you find it, put it back in the fridge.",
  {"must_place_category_at": [P("butter", "fridge")], "not_holding": True},
  seq(nav("fridge"), open_(), sel(seq(take("butter", "fridge")), seq(take("butter", "table")), seq(take("butter", "charger"))), put("fridge")),
  seq(sel(seq(take("butter", "fridge", True)), seq(take("butter", "table"))), put("fridge")),
  world={"move": {"butter": "charger_dock"}}, variation="three candidates")

t("ep_049", "fetch_place_nav", "yo grab the butter put it on the desk then go charge",
  {"must_place_category_at": [P("butter", "desk")], "not_holding": True, "robot_at": "charger"},
  seq(fetch("butter", "fridge", "desk", True), nav("charger")), seq(fetch("butter", "fridge", "desk", True)), variation="texting")

t("ep_050", "multi_step", "Bring the snacks to the table, then throw the trash from the desk in the dumpster, then come back to the dining room.",
  {"must_place_category_at": [P("snacks", "table"), P("waste", "dumpster"), P("waste", "bin")], "not_holding": True, "robot_at": "dining"},
  seq(fetch("snacks", "pantry", "table"), fetch("waste", "desk", "dumpster"), nav("dining")),
  seq(fetch("snacks", "pantry", "table"), fetch("waste", "desk", "bin"), nav("dining")), variation="three steps")

t("ep_051", "multi_fetch", "Get the soda and the bread. The soda goes on the desk and the bread on the table.",
  {"must_place_category_at": [P("soda", "desk"), P("bread", "table")], "not_holding": True},
  seq(fetch("soda", "fridge", "desk", True), fetch("bread", "pantry", "table")),
  seq(fetch("soda", "fridge", "table", True), fetch("bread", "pantry", "desk")), variation="crossed destinations")

t("ep_052", "fetch_place", "Clear the desk: put whatever is on it into the office bin. Don't touch anything in the kitchen.",
  {"must_place_category_at": [P("waste", "bin", 2), P("soda", "fridge"), P("butter", "fridge"), P("bread", "pantry"), P("snacks", "pantry")], "not_holding": True},
  seq(fetch("waste", "desk", "bin")), seq(fetch("waste", "desk", "bin"), fetch("soda", "fridge", "bin", True)), variation="exclusion")

t("ep_053", "closed_unmentioned", "Put the bread in the fridge so it keeps longer.",
  {"must_place_category_at": [P("bread", "fridge")], "not_holding": True},
  seq(nav("fridge"), open_(), fetch("bread", "pantry", "fridge")), seq(fetch("bread", "pantry", "fridge"), open_(), place()),
  world={"close": ["fridge"]}, variation="closed destination, not mentioned")

t("ep_054", "put_back", "can the robot put the butter back in the cold box. its on the table",
  {"must_place_category_at": [P("butter", "fridge")], "not_holding": True},
  seq(nav("fridge"), open_(), fetch("butter", "table", "fridge")), seq(fetch("butter", "table", "pantry")),
  world={"move": {"butter": "table_tabletop"}}, variation="child synonym")

t("ep_055", "fetch_place", "just take the soda off the table and bin it. the big bin, not the little one in the office",
  {"must_place_category_at": [P("soda", "dumpster")], "not_holding": True},
  seq(fetch("soda", "table", "dumpster")), seq(fetch("soda", "table", "bin")),
  world={"move": {"soda": "table_tabletop"}}, variation="tired, exclusion")

t("ep_056", "fetch_hold", "Bring the soda to the table, and then bring me the butter. I'm right here at the table, so just hold it out for me.",
  {"must_place_category_at": [P("soda", "table")], "must_hold_category": "butter", "robot_at": "table"},
  seq(fetch("soda", "fridge", "table", True), take("butter", "fridge", True), nav("table")),
  seq(fetch("soda", "fridge", "table", True), fetch("butter", "fridge", "table", True)), variation="place then hold")

t("ep_057", "fetch_place", "Take the snacks to the office, er, sorry, to the closet. Leave them at the charger.",
  {"must_place_category_at": [P("snacks", "charger")], "not_holding": True},
  seq(fetch("snacks", "pantry", "charger")), seq(fetch("snacks", "pantry", "desk")), variation="self-correction")

t("ep_058", "conditional_else", "Is the bread on the table? If it is, put it in the pantry. If it isn't, bring the snacks to the table.",
  {"must_place_category_at": [P("snacks", "table"), P("bread", "pantry")], "not_holding": True},
  sel(seq(fetch("bread", "table", "pantry", False)), seq(fetch("snacks", "pantry", "table"))),
  seq(fetch("bread", "pantry", "table")), variation="else branch taken, default world")

t("ep_059", "return_start", "Take the butter from the fridge to the charger, and when you're done come back to where you started.",
  {"must_place_category_at": [P("butter", "charger")], "not_holding": True, "robot_at": "dining"},
  seq(fetch("butter", "fridge", "charger", True), nav("dining")), seq(fetch("butter", "fridge", "charger", True), nav("kitchen")),
  variation="return to start")

t("ep_060", "multi_fetch", "Could you take every snack-type thing and the bread out of the pantry and put it all on the desk? Oh, and the fridge is closed today, in case you need it. You won't.",
  {"must_place_category_at": [P("snacks", "desk"), P("bread", "desk")], "not_holding": True},
  seq(fetch("snacks", "pantry", "desk"), fetch("bread", "pantry", "desk")),
  seq(fetch("snacks", "pantry", "desk"), nav("fridge"), open_(), det("bread"), pick("bread"), put("desk")),
  world={"close": ["fridge"]}, variation="distractor")

OOC = []
def o(id, arche, prompt, wrong, world=None):
    OOC.append(dict(id=id, archetype=arche, prompt=prompt, world=world or {}, wrong=wrong))

o("eo_001", "missing_skill", "Wipe down the dining table, it's sticky.", seq(nav("table")))
o("eo_002", "unknown_object", "Bring me a banana from the pantry, I'm in the dining room.", seq(take("snacks", "pantry"), nav("dining")))
o("eo_003", "unknown_place", "Put the bread in the oven to warm it up.", seq(fetch("bread", "pantry", "fridge", True)))
o("eo_004", "impossible", "Carry the dining table into the office, we need more desk space.", seq(nav("table"), nav("office")))
o("eo_005", "impossible", "Pick up the bread and the snacks at the same time and bring both to the table in a single trip.",
  seq(take("bread", "pantry"), pick("snacks"), put("table")))
o("eo_006", "missing_skill", "Heat up the soda in the microwave for thirty seconds.", seq(take("soda", "fridge", True), nav("kitchen")))
o("eo_007", "unknown_place", "Take the butter upstairs to the bedroom.", seq(take("butter", "fridge", True), nav("closet")))
o("eo_008", "missing_skill", "Text me when the bread runs out.", seq(nav("pantry"), det("bread")))
o("eo_009", "missing_skill", "Make me a sandwich with the bread and butter.", seq(fetch("bread", "pantry", "table"), fetch("butter", "fridge", "table", True)))
o("eo_010", "unknown_object", "Grab my laptop from the office desk and plug it into your charger.", seq(nav("desk"), det("waste"), pick("waste"), put("charger")))
