# The manipulator frames' closed-class English (parse.py, plan.py, lexicon.py, grounding.py):
# connectives, prepositions, pronouns, negation, politeness, verb synonyms and the verbs no robot
# skill covers. Knowledge of English, not of any robot or world: a synonym counts only when the
# contract verb it stands for is published, and every name the robot acts on comes from the
# contract's vocabulary. Phrases are written as the normalizer leaves them (lower case, contractions
# expanded: "do not", "it is").

# Operator verbs that mean a contract verb (the key lists the operator's words by the verb they
# mean); used only when the contract publishes that verb (lexicon.py).
synonyms:
  go:
    [walk, roll, run, hurry, rush, wander, make your way, swing by, stop by, drop by, pass by, come,
     get over, get to, get over to, get yourself to, reach, arrive, enter, cruise, advance, continue, park, sit, wait at, stay at, wait by,
     wait next to, wait near, stay by, "wait for (me|us) (in|at|by|near|next to)", "hang out (at|by|in|near)", "hang around (at|by|in|near)", wait in, go wait in, go wait at, go and wait in,
     go and wait at, wait inside]
  visit:
    [tour, patrol, "circle (through|around|round|)", "loop (through|around|round)", "do (a|the) (round|rounds|loop|lap|tour) of",
     "make (a|the) (round|rounds) of", "go (round|around)", "go back and forth between", "shuttle between",
     "patrol between", "drive between", "go between"]
  go back:
    [circle back, get back, head back, make it back]
  end up:
    [wrap up, finish, end, conclude]
  stop at:
    [stop]
  check:
    [inspect, examine, verify]
  look:
    [peek, peer, glance]
  search:
    [seek, hunt, rummage, explore, browse, search through, look through, look in, look inside,
     look around, try]
  detect:
    [identify]
  see:
    [notice]
  find:
    [discover]
  grab:
    [snatch, seize, nab]
  get:
    [obtain, acquire, go get, procure]
  take:
    [remove, pull out, take out]
  lift:
    [lift up]
  grasp:
    [hold, keep, hold on to, hold onto, hang on to, hang onto, keep holding, keep hold of]
  bring:
    [bring back]
  fetch:
    [go fetch]
  deliver:
    [hand over, give, hand]
  put:
    [hide, stow, tuck, throw, toss, chuck, dump, dispose, discard, stash, position, unload, plop, stick, shove, plonk,
     lay, slip, throw away,
     throw out, get rid of, dispose of]
  pick:
    [touch, gather, round up]
  move:
    [move, relocate, transfer, shift]
  carry:
    [transport]
  drop:
    [drop]
  return:
    [return]
  open:
    [unseal]
  close:
    [seal, slam]

# Verbs that, with a thing and a destination ("move the bread to the table"), mean fetch-and-deliver.
transfer_verbs:
  [bring, carry, deliver, fetch, get, give, hand, hand over, move, relocate, return, take, transfer,
   transport]

# Transfer verbs that, with no destination said, bring the thing to the one who asked ("bring the
# snacks"); "get"/"grab"/"take" only fetch.
toward_speaker:
  [bring, bring back, fetch, go fetch]

# Navigation verbs that mean coming back: the robot goes there even if the errand before failed.
back_verbs:
  [circle back, come back, get back, go back, head back, make it back, return]

# Perception verbs whose direct object is the place searched (the others name the thing sought).
search_place_first:
  [browse, check, examine, explore, inspect, look around, look in, look inside, look through,
   rummage, scan, search, search through, visit]

# Verbs no skill covers, by the capability a refusal names. Consulted only after the contract's
# own verbs, so a robot that publishes a skill for one of these simply gets it.
out_of_contract:
  speaking:
    [say, tell, ask, speak, talk, announce, greet, sing, shout, yell, answer, reply, explain,
     describe, chat, introduce, hello, whisper, let, inform]
  reading aloud:
    [read]
  reporting back:
    [report]
  switching things on or off:
    [turn on, turn off, switch on, switch off, switch, turn, flip, toggle, activate]
  pressing buttons:
    [press]
  pushing things:
    [push]
  calling (e.g. an elevator):
    [call]
  ringing:
    [ring]
  operating appliances:
    [start]
  plugging things in:
    [plug, unplug]
  switching lights:
    [dim]
  locking:
    [lock, unlock]
  following a person continuously:
    [follow, track, accompany, escort, chase, shadow]
  counting:
    [count, tally]
  measuring:
    [measure]
  weighing:
    [weigh]
  flying:
    [fly]
  jumping:
    [jump]
  climbing:
    [climb]
  swimming:
    [swim]
  dancing:
    [dance]
  teleporting:
    [teleport]
  charging the battery:
    [charge, recharge]
  cleaning:
    [clean, wipe]
  washing:
    [wash]
  vacuuming:
    [vacuum]
  mopping:
    [mop]
  sweeping:
    [sweep]
  cooking:
    [cook, bake]
  heating:
    [heat, microwave]
  cutting:
    [cut, slice]
  pouring:
    [pour]
  filling:
    [fill]
  watering:
    [water]
  feeding:
    [feed]
  eating:
    [eat]
  drinking:
    [drink]
  playing:
    [play]
  watching:
    [watch]
  taking pictures:
    [photograph]
  recording:
    [film, record]
  waiting:
    [wait]
  sleeping:
    [sleep]
  folding:
    [fold]
  stacking:
    [stack]
  sorting:
    [sort]
  emptying:
    [empty]
  repairing:
    [fix, repair]
  building:
    [build]
  painting:
    [paint]
  writing:
    [write]
  drawing:
    [draw]
  printing:
    [print]
  messaging:
    [email, text, send]
  ordering:
    [order]
  buying:
    [buy]
  paying:
    [pay]
  kicking:
    [kick]
  guarding:
    [guard]
  monitoring:
    [monitor]
  remembering:
    [remember]
  spinning:
    [spin]
  waving:
    [wave]
  hugging:
    [hug]
  knocking:
    [knock]
  leading a person:
    [lead, guide]

# Words that carry no task content wherever they appear at the start of a clause.
fillers:
  [actually, again, alright, also, carefully, finally, first, gently, hello there, hey, hi,
   immediately, just, kindly, lastly, now, ok, okay, please, quickly, right, robot, slowly, so, then,
   too, well]

# Politeness and framing in front of the verb ("Could you please ..."); matched longest first.
lead_ins:
  [can robot, could robot, can the robot, could the robot, would the robot, will the robot, robot can you,
   robot could you, robot please, after that, afterwards, alright so, also, and, any chance you could, attempt to, be a dear and,
   be kind enough to, be so kind as to, be sure to, begin by, can you, can you please,
   can you possibly, could you, could you go ahead and, could you please, could you possibly,
   "(could|can|would|will) you (maybe|perhaps|possibly|kindly|just) (please|)",
   "(would you|could you|can you|please|) be (a star|a dear|an angel|a love|a gem|a champ) (and|)",
   "(my|your|our|the) (mom|mum|dad|boss|manager|wife|husband|partner|friend|sister|brother|colleague|roommate|flatmate|kid|son|daughter|nurse|doctor|teacher) (says|said|wants you to|asked you to|would like you to|needs you to|told me to tell you to)",
   do me a favor and, do me a favour and, do not forget to, do you mind, erm, feel free to, finally,
   first, go ahead and, good afternoon, good evening, good morning, hello, hey, hey robot, hey there,
   hi, i need, i need you to, i want, i want you to, "(i|we) (want|would like|need|wanna|would love) to",
   "(i was wondering|i am wondering|i wonder|wondering) if you (could|would|can|might)",
   i will need you to, "i would (appreciate|love) it if you (could|would|can|)", i would like,
   i would like you to, i would love for you to,
   is there any chance you could, "it would be (great|nice|lovely|helpful|good|wonderful) if you (could|would|can|)",
   "(is it|would it be|will it be|could it be) (possible|ok|okay|alright|all right|fine) (for you|) to",
   just, only, kindly, lastly, let us, make sure that you, make sure to, make sure you, mind, mission,
   next, now, oh, ok, ok so, okay, okay so, once done, please, please go ahead and, proceed to,
   remember to, right so, robot, so, start by, task, the last step is to, the next step is to,
   the task is to, then, time to, to begin, to start, try and, try to, uh, um, we need to,
   we need you to, well, when done, when finished, when you are done, will you, would you,
   would you be kind enough to, would you be so kind as to, would you kindly, would you mind,
   "(would|do) you mind (terribly|awfully|very much|too much|at all)",
   would you please, yo, you, you are to, you can, you could, you have, you have been, you have to,
   you may, you must, you need to, you should, you will, your job is to, your task is to]

# Past forms and participles that suffix rules cannot undo ("found" -> "find").
irregular:
  found: find
  brought: bring
  took: take
  taken: take
  got: get
  gotten: get
  went: go
  gone: go
  came: come
  held: hold
  holding: hold
  left: leave
  kept: keep
  saw: see
  seen: see
  put: put
  set: set
  shut: shut
  threw: throw
  thrown: throw
  gave: give
  given: give
  ran: run
  drove: drive
  driven: drive
  laid: lay
  spotted: spot
  dropped: drop
  grabbed: grab
  stopped: stop
  told: tell
  said: say
  flew: fly
  swam: swim
  began: begin
  done: do
  did: do
  carried: carry
  tried: try
  emptied: empty
  retrieved: retrieve

# Connectives that begin a clause, by the tag the planner reads. Tags in `strong_markers` always
# start a new clause; "and"/"or" only when a verb follows.
markers:
  then:
    [then, and then, after that, afterwards, afterward, next, subsequently, later, finally, lastly,
     at the end, in the end, when done, once done, when finished, when you are done,
     once you are done, from there, after this, and finally, and lastly, to finish, to end]
  if_so:
    [if so, if yes, and if so, if it does]
  if:
    [whether, to see if, to see whether, if, in case, provided, assuming, only if, but only if,
     and only if, if and only if, should you, and should you, but should you]
  earlier:
    [before that, but before that, prior to that, before doing that, but before doing that,
     before you do that, but first, first of all, before anything else, first thing, to start with,
     to begin with]
  while:
    [until, till, while, whilst]
  reason:
    ["so (my|his|her|their|our|your|nobody|no one|he|she|they|it|we|i|you|that|people|everyone|someone|nothing)",
     because, since, as i, cause]
  without:
    [without, but without, and without]
  unless:
    [unless]
  correction:
    [scratch that, strike that, forget that, no wait, wait no, actually no, no actually, i mean, or rather,
     make that, correction, on second thought, on second thoughts, change of plan, change of plans,
     never mind that, sorry i mean, no sorry, sorry no, no no, wait actually]
  otherwise:
    ["if no ,", if nope, if they are not there, if they are not, if they are missing, if it is missing, if the answer is no, if it does not, if they do not, if it did not, if that is not the case,
     if not so, if not available, if unavailable, if it is not available, if it is unavailable,
     if that is not available, if none is available, if there is none available, otherwise, else, or else, failing that, if not, if that fails, if unsuccessful,
     if that does not work, if no luck, no luck there, no luck, if no luck there, if it is not,
     if it is not there, if not there, if not found, when not found, and if not,
     "(if|and if|but if) you (can not|could not|do not|did not|fail to) (manage|make it|do it|finish|get it done) (it|that|) (in|within|) (that|the|) (time|)",
     "(if|and if|but if) you (can not|could not) ,", "if (that|it) is not possible", "if not possible"]
  always:
    [either way, in any case, in either case, regardless, no matter what, whatever happens,
     in all cases, whether or not, even if, anyway, anyhow, no matter whether, regardless of whether,
     regardless of the outcome, whatever the outcome, in every case]
  if_needed:
    [only if needed, if needed, only if necessary, if necessary, if need be, as needed, when needed,
     only when needed, only if required, if required, as a fallback, as a backup, as a last resort,
     only if you have to, if you have to, only then, and only if needed, only as a fallback,
     and only then, only if it comes to that, if it comes to that]
  after:
    [after, once, as soon as, when, having, only after, but only after, not before, only once]
  before:
    [before, prior to, ahead of]
  and:
    [and, but, so, and also, as well, plus]
  or:
    [or]

# The tags that always begin a new clause.
strong_markers:
  [correction, after, always, before, earlier, if, if_needed, if_so, otherwise, reason, then, unless, while,
   without]

# Prepositions by the role they mark; "at" covers on/in/at, whose meaning depends on the verb.
prepositions:
  to:
    [to, into, onto, toward, towards, over to, up to, back to, down to, back into, back onto]
  at:
    ["on", in, inside, at, within, on top of, inside of, by, over at, back in, back at, back on,
     out at, upon]
  near:
    [in front of, near, next to, beside, behind, close to, alongside]
  from:
    [from, out of, off of, "off", from inside, from within, from on top of, away from, out from]
  for:
    [for]
  with:
    [with]
  via:
    [via, through, by way of, passing through, past]
  except:
    [except, but not, other than, apart from, excluding, except for, besides, instead of, not]

# Verb particles ("put it down").
particles:
  [along, around, aside, away, back, down, "off", out, over, up]

# Words for the operator.
operator_words:
  [me, myself, ourselves, us]

# Words that refer back to an object already named.
pronouns:
  [it, item, itself, object, one, ones, same, that, them, these, they, thing, things, this, those]

# Words that may trail a clause and mean nothing there.
trailing:
  [afterwards, again, also, anyway, cheers, either, first, instead, later, neither, now, please,
   quickly, thanks, then, thx, too, ty]

# Pronouns and quantifiers that refer to several objects.
plural_pronouns:
  [all, both, each, them, these, they, those]

# Places named by pronoun.
place_pronouns:
  [here, there]

# Quantifiers in front of a category.
quantifiers:
  [all, both, each, entire, every]

# Participles of a finished step ("once found").
participles:
  [brought, done, finished, found, gone, got, gotten, grabbed, left, picked, placed, put, seen, set,
   taken]

# Verbs of a goal state ("the bread ends up on the table").
goal_verbs:
  [belong, belongs, end, ends, get, gets, go, goes, land, lands, stays, winds]

# Words in front of a held object ("come back with it").
hold_words:
  [carrying, holding, with]

# Words that say furniture is closed.
closed_words:
  [closed, locked, shut]

# Indefinite words (never names).
any_words:
  [all, any, anything, anywhere, everything, nothing, something, somewhere, whatever, whichever]

# Verbs of a statement about where something is ("the bread is in the pantry").
copulas:
  [are, be, can, contain, contains, could, has, have, holds, is, lie, lies, live, lives, may, might,
   must, rests, should, sit, sits, stays, was, were, will]

# Words inside such a statement that do not change where.
copula_fillers:
  [all, already, also, always, be, been, both, currently, each, either, found, generally, kept, left,
   likely, located, lying, maybe, normally, not, now, often, out, perhaps, placed, possibly,
   probably, put, sitting, sometimes, somewhere, still, stored, supposed, to, typically, usually,
   waiting]

# Words that say something is not there.
absence:
  [absent, empty, fail, failed, fails, gone, lacking, missing, none, nothing, nowhere, unavailable,
   unsuccessful]

# Phrases meaning every place the object may be.
everywhere:
  [all locations, all over, all places, all possible locations, all spots, all the locations,
   all the places, any location, anywhere, apartment, around, each location, each place,
   every location, every place, every possible location, every spot, everywhere, home, house,
   possible locations, wherever, whole apartment, whole house, flat, whole flat, "(the|this) (place|building)",
   whole place, whole building]

# Negations, each read as "not".
negations:
  [avoid, be careful not to, can not, do not, do not bother to, do not ever, does not,
   make sure not to, never, "no", no need to, not, please do not, refrain from, there is no need to,
   try not to, will not, without, you can not, you must not, you should not]

# Phrases that say the robot ends with nothing in its gripper.
empty_handed:
  [carrying nothing, empty handed, empty-handed, free-handed, hands free, holding nothing,
   not carrying anything, not holding anything, nothing in your hands, the gripper empty, unburdened,
   with an empty gripper, with an empty hand, with empty hands, with free hands, with nothing,
   with nothing in hand, with nothing in the gripper, with nothing in your gripper,
   with nothing in your hand, with the gripper empty, with your hands free,
   without anything in the gripper, without anything in your hand, without holding anything,
   your gripper empty, your hands empty]

# Whole clauses that ask for nothing the robot has to do ("that is all", "stay there").
noops:
  [and stop, and wait, be done, cheers, done, good luck, hurry, leave it at that, please, quickly,
   remain, remain here, remain there, remain there afterwards, stay, stay here, stay put, stay there,
   stay there afterwards, stay there until i come, stop, stop then, stop there, thank you, thanks,
   that is all, that is it, that will be all, wait, wait for me, wait for me there, wait here,
   wait there, wait there for me, you are done, leave it open, leave them open, keep it open,
   keep them open, leave it like that, leave it as it is, leave them as they are]

# Phrases for the gripper ("in your hand").
in_hand:
  [in hand, in its gripper, in the gripper, in the hand, in your gripper, in your hand,
   in your hands]

# Auxiliaries inside a clause ("only after grabbing it *should you* head back").
aux_pairs:
  [can you, could you, do you, must you, should you, will you, would you, you can, you have to,
   you must, you need to, you should, you will]


# Phrases the manipulator frames read as one construction (parse.py), in the order they are tried.
# "give up and go home": the trying ends there.
give_up: [give up, stop trying, quit trying, call it off, call it a day, abandon it, abort, quit]
# Interjections set off by commas ("wait, no, ..."); those of them that take back what was just said
# ("actually" alone adds as often as it corrects: "actually, grab the soda too").
interjections: ["no", wait, actually, sorry, oops, hmm, hm, erm, er, um, uh, uhm, ah, eh, nope, oh, whoops]
self_correcting: ["no", wait, sorry, oops, whoops, nope]
# "Second, grab the bread ...": the steps of a numbered list.
enumerators: [second, secondly, third, thirdly, fourth, fourthly, fifth, next]
# Where a bulk of things should end up ("everything on the desk goes in the bin").
goal_predicates: [needs to go, need to go, has to go, have to go, should go, must go, ought to go, needs to be,
                  need to be, has to be, have to be, should be, must be, should end up, i would like, i want,
                  i need, i would love, goes, go, belongs, belong, ends up]
bulk_leads: [whatever, everything, all, every, each, both, anything]
# Where one thing should end up ("the butter needs to be in the fridge"; not "should be", which may
# be a belief).
obligations: [needs to be, need to be, has to be, have to be, must be, ought to be, needs to go, need to go,
              has to go, have to go, must go, ought to go, needs to end up, has to end up, must end up,
              should live, should be kept, should be stored, should stay, needs to live, has to live,
              belongs, belong]
# In front of a second belief ("..., or maybe I put it in the fridge").
hedges: [maybe, perhaps, probably, possibly]
# Gerunds of a trip after "without" ("without going through the kitchen").
going: [going, passing, driving, entering, visiting, stopping, heading, walking, cutting]
# A state to bring about ("make sure the fridge is closed").
state_goals: [make sure, make sure that, ensure, ensure that, see that, see to it that, check that, be sure]
# A place ruled out ("stay out of the kitchen").
keep_out: [stay out of, keep out of, stay away from, keep away from, steer clear of, keep clear of,
           stay clear of, avoid]
# Uncertainty in front of "if"/"whether" ("can't remember if the chips are in the fridge or the pantry").
unsure_leads: [can not remember, do not remember, i can not remember, i do not remember, i forget, i forgot,
               not sure, i am not sure, i do not know, do not know, no idea, i have no idea, i wonder]
