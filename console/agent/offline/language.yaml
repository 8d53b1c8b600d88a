# The operator's English that the offline synthesizer's pipeline stages read: knowledge of the
# language, not of any robot or world (those come from the contract and its vocabulary).
# normalize.py reads `contractions`, `possessive_is`, `filler`, `abbreviations`; segment.py reads
# `connectives`; the frame stages read the rest.

# "'s" after a noun is "is"/"has" when one of these follows ("the bread's gone"), else a possessive.
possessive_is: [been, gone, got, in, "on", at, still, not, already, fine, ok, okay, closed, open, shut,
                out, over, there, here, empty, full, sitting, lying, back, done, ready, supposed,
                probably, usually, kept, stored, located, left, too, also, stale, bad, old, missing,
                nowhere, somewhere, under, inside, behind, near, by, next, all, just, really, good,
                right, a, an, the, my, your, our, fresh, cold, warm, broken, blocked, going, coming,
                waiting, standing, there, where, what, probably, always, never, normally, likely]

# Words the operator types as shorthand, read as what they stand for (said back in a note only when
# the reading changes meaning).
abbreviations:
  pls: please
  plz: please
  thx: thanks
  ty: thanks
  u: you
  ur: your
  r: are
  asap: now
  rn: now
  w/: with
  w/o: without
  b4: before
  2nd: second
  1st: first
  3rd: third
  thru: through
  til: until
  till: until
  wanna: want to
  gonna: going to
  gotta: have to
  lemme: let me
  gimme: give me
  dunno: do not know
  kinda: kind of
  sorta: sort of
  ok: okay
  im: i am
  ive: i have
  dont: do not
  doesnt: does not
  didnt: did not
  cant: can not
  isnt: is not
  arent: are not
  youre: you are
  theyre: they are
  theres: there is
  thats: that is
  whats: what is
  wheres: where is
  teh: the
  n: and
  k: okay
  kk: okay
  thnx: thanks
  thanx: thanks
  thnks: thanks
  tnx: thanks
  thks: thanks
  bc: because
  cuz: because
  coz: because
  pl: please
  sth: something
  smth: something
  frm: from
  nav: navigate
  abt: about
  bout: about
  nxt: next
  bk: back
  rm: room
  ppl: people
  tmrw: tomorrow
  w8: wait
  gr8: great
  ofc: of course
  idk: i do not know
  btw: by the way

# How a sentence that only makes conversation starts ("Hope you're charged up!", "How are you
# today?"): such a sentence, naming nothing of the robot's world, is chatter.
social_leads: [hope, i hope, hoping, how are you, how is it going, hope all is well, have a nice, have a good,
               good job, well done, nice work, great work, you are the best, you rock, love you, miss you,
               long time no see, nice to see you, good to see you, glad you are here]

# Words and phrases that carry no task content anywhere (politeness, greetings, chatter glue).
# Each is consumed as filler by the coverage accounting; longest phrases first is the reader's job.
filler:
  - please
  - lol
  - haha
  - hahaha
  - lmao
  - hehe
  - xd
  - kindly
  - thanks
  - thank you
  - thanks a lot
  - thanks a ton
  - thanks so much
  - thank you so much
  - cheers
  - ta
  - hey
  - hi
  - hello
  - hello there
  - hey there
  - yo
  - good morning
  - good afternoon
  - good evening
  - okay
  - okay so
  - alright
  - all right
  - so
  - well
  - um
  - uh
  - erm
  - er
  - uhm
  - ah
  - eh
  - hmm
  - oh
  - right
  - real quick
  - exactly
  - quickly
  - quick
  - carefully
  - gently
  - for me
  - if you can
  - if you could
  - if you would
  - if possible
  - if you do not mind
  - when you get a chance
  - when you have a moment
  - when you can
  - at your convenience
  - no rush
  - no hurry
  - buddy
  - mate
  - robot
  - friend
  - pal
  - dear
  - sorry
  - sorry to bother you
  - i guess
  - i think
  - i suppose
  - maybe
  - perhaps
  - basically
  - actually
  - honestly
  - literally
  - obviously
  - of course
  - just
  - anyway
  - anyhow
  - by the way
  - btw
  - as well
  - too
  - also
  - now
  - right now
  - today
  - great
  - awesome
  - cool
  - perfect
  - lovely
  - nice
  - appreciate it
  - much appreciated
  - you are the best
  - you rock
  - love you

# Connectives that begin a clause, with the tag the frame stages read. segment.py cuts a sentence
# in front of every "strong" tag; "and", "or" and "," cut only where a new clause starts.
connectives:
  then: [then, and then, after that, afterwards, afterward, next, subsequently, later, finally,
         lastly, at the end, in the end, when done, once done, when finished, when you are done,
         once you are done, once that is done, when that is done, after this, and finally,
         and lastly, to finish, to end, from there, once finished, after which, and after that,
         then after that, and once that is done, once you have done that, when you have done that,
         after you are done, after you have done that, and after, and when done, after you finish]
  first: [first, first of all, to start, to begin, to begin with, start by, begin by, before anything else,
          first thing, firstly, first "off"]
  if: [if, in case, provided, provided that, assuming, only if, but only if, and if, but if, whether,
       to see if, to see whether, should you, and should you, but should you]
  otherwise: [otherwise, else, or else, failing that, if not, if that fails, if unsuccessful,
              if that does not work, if no luck, if not there, if not found, when not found,
              and if not, but if not, or if not, if there is none, if there are none, if none,
              and otherwise, but otherwise, if you can not, if you do not, if it is not there,
              if they are not there, no luck there, if nothing, in case it is not there, if nobody, if no one,
              if noone, if nobody does, if no one does, if nobody shows, if nobody comes]
  always: [either way, in any case, in either case, regardless, no matter what, whatever happens,
           in all cases, whether or not, even if, no matter whether, regardless of whether,
           whatever the outcome, in every case, both ways]
  after: [after, once, as soon as, when, whenever, the moment, the minute, the second, until, till,
          only after, but only after, not before, only once]
  before: [before, prior to, ahead of, but before that, before that, before you do that, but first]
  while: [while, whilst, as long as, for as long as, during]
  unless: [unless, except if, except when]
  and: [and, but, so, and also, plus, as well as, also, and then also]
  or: [or, or maybe, or perhaps]
strong_connectives: [then, first, if, otherwise, always, after, before, while, unless]

# Everyday words of commands, known so that typo correction never reads them as something else and
# can correct towards them ("cna" -> "can", "yuo" -> "you").
function_words: [the, a, an, to, from, in, "on", at, of, for, with, into, onto, out, "off", up, down,
                 back, it, them, they, me, my, you, your, we, us, our, i, is, are, am, was, be,
                 can, could, would, will, should, must, do, does, did, not, "no", and, or, but, if,
                 there, here, this, that, these, those, one, ones, all, both, each, every, some,
                 any, other, another, what, where, which, who, whatever, wherever, whichever,
                 again, first, second, third, last, next, room, place, thing, things, have, has,
                 get, take, put, bring, go, come, leave, keep, find, look, check, grab, move, set,
                 drop, give, carry, fetch, pick, open, close, shut, want, need, like, please,
                 thanks, when, then, once, after, before, until, while, nothing, everything,
                 something, anything, none, either, neither, just, also, too, so, only, still,
                 now, later, instead, except, without, around, over, near, next, by, same, where]

# Time and manner phrases that say nothing the robot does ("sitting out *all day*"); removed
# wherever they stand.
idle_phrases: [wherever it is, wherever they are, wherever it may be, wherever you find it, does not matter which one, does not matter which, no matter which one, whichever one, any of them is fine,
               "(when|whenever|if|once) you (have|get|got|find|have got) (a|an|the|some|) (spare|free|) (sec|second|moment|minute|min|chance|bit|break|time|opportunity)",
               "if (it is|it would be) not (too much|) (trouble|bother|a bother|a problem)", "if you (do|would|will) not mind",
               to take with you, to take along, to bring along, to carry along, to have with you, for a moment, for a bit, for a sec, briefly, one at a time, one by one, one after the other, one after another, in this order, in that order, all day, all morning, all afternoon, at the moment, for now, right now, lately,
               this morning, this afternoon, tonight, today, yesterday, as usual, as always,
               for a while, for ages, at once, real quick, in a bit, straight, directly, immediately, right away,
               "(and|) (please|) (be|make it) (quick|fast|snappy|careful|gentle|quick about it)", hurry up,
               when you can, if you can, heads up, just so you know, fyi,
               by the way, not sure which, not sure where, no idea which, i am not sure which,
               i do not know which, not sure, i guess, i think, i suppose, i reckon, obviously,
               of course, to be honest, honestly, you know, until further notice, until i say otherwise,
               until i tell you otherwise, until you hear from me, until i say so, until i am back,
               while you are there, while you are at it, while you are in there, while you are over there,
               please and thank you, and thank you, thank you very much, thank you so much, many thanks,
               "(no|not in a) (rush|hurry)", take your time,
               at your convenience, when you are free, you have earned it,
               you deserve it, you earned it, good job, well done, great job, nice work, thanks in advance,
               you are the best, you rock, lol, haha, hahaha, lmao, hehe, xd, this time, for once,
               until i need you, until you are needed, nothing to carry, nothing to carry right now]

# Ways to name whatever the robot holds now: the object in its gripper, from the robot's state.
held_phrases: ["(whatever|what) you are (holding|carrying)", "(whatever|what) you have",
               "(whatever|what) is in your (gripper|hand)"]

# Words that may stand after a thing without changing which thing it is ("the rubbish *sitting*
# on the desk", "the one on the desk *alone*").
trailing_participles: [sitting, lying, kept, stored, located, left, placed, waiting, standing,
                       alone, there, here, over, out, again, currently, presently, still, now, already,
                       usually, normally, right now, at the moment, brought, taken, moved, carried, delivered,
                       returned, fetched]

# "the first one", "the latter": a pick from the list of names the command gave just before.
ordinals: {first: 0, former: 0, second: 1, third: 2, fourth: 3, fifth: 4, last: -1, latter: -1,
           final: -1}

# Numbers as words (counts, attempts, laps); "a couple" is two.
numbers: {one: 1, two: 2, three: 3, four: 4, five: 5, six: 6, seven: 7, eight: 8, nine: 9, ten: 10,
          once: 1, twice: 2, thrice: 3, a couple: 2, a few: 3, couple: 2, several: 3}

# Words after a count that make it the number of times the whole trip is made ("three times",
# "twice", "5 rounds"); "once", "twice", "thrice" need none.
repeat_nouns: [times, time, rounds, round, laps, lap, loops, loop, circuits, tours]

# Trying a step again: "if the grab fails just try again (two or three goes is fine)".
retry_phrases: [try again, retry, try once more, try it again, have another go, give it another go,
                another go, another try, have another try, keep trying, try a second time, redo it,
                attempt it again, try that again]
failure_words: [fails, fail, failed, slips, slipped, misses, missed, drops, dropped, does not work,
                did not work, goes wrong, went wrong, is unsuccessful, not work, not working, fumbles, fumble,
                fumbled, botches, botched, "(messes|messed|mess|screws|screwed|screw) up", flubs, flubbed,
                "(does not|did not|fails to|failed to) (let go|release it|grab it|get it|hold it)"]
attempt_words: [goes, tries, attempts, times, shots]
# The robot's own parts: a sentence about one of them ("the arm sometimes fails to let go") is a
# remark on how reliable the robot is, not a step.
robot_parts: [arm, arms, gripper, grippers, hand, hands, claw, claws, fingers, wheels, wheel, base, motor, motors,
              camera, cameras, sensor, sensors, battery, joints, wrist, grip]
# Failures that can only be a drive's ("if you get stuck on the way"): retrying means navigating again.
drive_failures: [get stuck, gets stuck, got stuck, are stuck, is stuck, stuck, is blocked, are blocked,
                 blocked, can not get through, can not get there, can not make it, get lost, gets lost,
                 lose your way, bump into something, hit something]
# The other words of a remark that only grants attempts ("give it up to three tries", "you get
# two attempts", "allow yourself 3 goes max").
attempt_grants: [give, it, you, yourself, get, have, allow, allowed, up, to, at, most, max, maximum, of,
                 so, and, then, a, total, just, only, ",", can, take, are, is, "no", more, than, in, all]

# A time limit on the whole task: "within two minutes", "give up after 90 seconds".
time_limit_leads: [do not spend more than, spend no more than, not spend more than, not more than, within, in under, in less than, no more than, at most, under, inside, before,
                   give up after, stop after, you have, you have got, you only have, you have only got, you get,
                   you have only, take no longer than, taking no longer than,
                   no longer than, in no more than, a maximum of, max]
time_units: {second: 1, seconds: 1, sec: 1, secs: 1, s: 1, minute: 60, minutes: 60, min: 60, mins: 60,
             hour: 3600, hours: 3600}
