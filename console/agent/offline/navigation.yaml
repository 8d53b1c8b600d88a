# The English of commands to a navigation + perception robot (a mobile base with waypoints and a
# detector), read by the navigation stages of the offline synthesizer (navigation_*.py).
# Knowledge of the language only: which robot skills exist, what they are called, which waypoints
# and detection classes there are and what they are called by people all come from the robot's
# contract. A phrase here that "stands for" a contract hint verb counts only when the contract
# publishes that verb.

# Shorthand typed without an apostrophe, read before typo correction (merged into the normalizer's).
abbreviations:
  dont: do not
  doesnt: does not
  didnt: did not
  isnt: is not
  arent: are not
  wasnt: was not
  cant: can not
  couldnt: could not
  wouldnt: would not
  shouldnt: should not
  havent: have not
  hasnt: has not
  theres: there is
  thats: that is
  whats: what is
  youre: you are
  theyre: they are
  im: i am
  ive: i have
  youve: you have
  youll: you will
  hes: he is
  shes: she is
  whos: who is
  anti-clockwise: counterclockwise
  counter-clockwise: counterclockwise
  anticlockwise: counterclockwise

# A word typed for another that a spelling check cannot catch (both are English): read as `read`
# unless the word before it is one of `unless_after` (or a comparative ending in -er).
confusables:
  than: {read: then, unless_after: [more, less, rather, other, fewer, longer, later, sooner, else]}

# Words that begin a clause as its subject (after them a connective such as "the moment" is one).
subjects: [you, i, we, they, he, she, it, someone, somebody, anyone, anybody, nobody, everyone,
           everybody, there, a, an, the, my, our, your, their, his, her, this, that, "no"]

# Said in front of a command without changing it.
modal_prefixes:
  - could you
  - can you
  - would you
  - will you
  - would you mind
  - could you please
  - can you please
  - would you please
  - you can
  - you could
  - you should
  - you will
  - you may
  - you need to
  - you have to
  - you must
  - you are going to
  - i would like you to
  - i would like it if you
  - i would love it if you
  - i want you to
  - i need you to
  - we need you to
  - i am asking you to
  - go ahead and
  - be sure to
  - make sure to
  - make sure you
  - remember to
  - do not forget to
  - never forget to
  - do remember to
  - feel free to
  - try and
  - please

# More chatter that carries no task content (language.yaml's `filler` is read too).
filler:
  - "(and|) let (them|him|her|the person|people|it) (pass|go by|get by|through|past|go past)"
  - though
  - instead
  - straight
  - directly
  - today
  - lately
  - tonight
  - this morning
  - this afternoon
  - for me
  - for us
  - in that order
  - in this order
  - in order
  - in any order
  - any order you like
  - any order you want
  - in whatever order
  - whatever order
  - in the order given
  - in the order i said
  - here is the plan
  - the plan is
  - here is what i need
  - here is what to do
  - here is the thing
  - and so on
  - etc
  - as usual
  - like always
  - if that makes sense
  - got it
  - you know
  - safely
  - all the way
  - at any point
  - at any time
  - at some point
  - as you go

# Leave to do what the clause next to it says ("turn if you need to"): not a condition, not a command.
permission: [if you need to, if you have to, if you must, if necessary, if needed, if need be, if required,
             as needed, as necessary, when needed, where needed, when necessary, if it helps]

# The words of a verb phrase that follow the verb without changing it ("drive *over* to").
particles: [over, "on", out, along, "off", down, up, across, around, round, by]

# Operator phrases for what a contract hint verb says: phrase -> the contract verb it stands for.
verbs:
  take a trip to: go
  take a drive to: go
  make your way to: go
  keep your camera on: keep facing
  keep the camera on: keep facing
  "follow (them|him|her|the person|that person) with (the|your) camera": keep facing
  "(track|keep track of) (them|him|her)": keep facing
  "(have|take) a (quick|short|brief|good|little|) look around": look around
  "(have|take) a (quick|short|brief|good|little) look": look around
  point your camera at: keep facing
  point the camera at: keep facing
  do a full turn: spin
  do one full turn: spin
  make a full turn: spin
  make one full turn: spin
  do a complete turn: spin
  do a full rotation: spin
  do a full circle: spin
  make a full circle: spin
  do a 360: spin
  do a full spin: spin
  do a spin: spin
  do a full turn on the spot: spin
  make your way over to: go
  make your way back to: return
  make your way back: return
  find your way back to: return
  find your way back: return
  find your way to: go
  pop over to: go
  pop to: go
  pop by: visit
  drop by: visit
  drop in at: visit
  drop in on: visit
  stop by: visit
  stop off at: visit
  swing by: visit
  swing past: visit
  pop by: visit
  pop over to: go
  call at: visit
  call in at: visit
  check on: visit
  check in on: visit
  check out: visit
  look in on: visit
  run out to: go
  run over to: go
  run to: go
  run: go
  walk: go
  walk to: go
  wander: go
  cruise: go
  zip: go
  get to: go
  been to: visit
  been at: visit
  get over to: go
  get yourself to: go
  reach: go
  show: go
  guide: go
  lead: go
  continue to: go
  carry on to: go
  go on to: go
  move on to: go
  press on to: go
  go over to: go
  get back to: return
  roll: move
  park: end at
  park by: end at
  park at: end at
  park in front of: end at
  end up at: end at
  wrap up at: end at
  stay at: end at
  remain at: end at
  head for: head
  head over to: head
  do a round of: patrol
  loop: patrol
  circle: patrol
  go round: patrol
  go around: patrol
  cover: patrol
  revolve: spin
  twirl: spin
  pivot: turn
  scan the area: scan
  look about: look around
  have a look around: look around
  take a look around: look around
  glance around: look around
  look for: look around
  search for: look around
  search: look around
  hunt for: look around
  find: look around
  come: go
  come over to: go
  hang around: wait
  remain: wait
  linger: wait
  stick around: wait
  hang about: wait
  hang out: wait
  sit tight: wait
  stand still: wait
  hold your position: hold
  hold position: hold
  hang on: wait
  keep watch: watch for
  keep watch for: watch for
  keep an eye out: watch for
  keep an eye out for: watch for
  be on the lookout for: watch for
  stand guard: watch for
  wait around for: wait for
  keep an eye on: face
  "(look at|face|watch|turn to face|turn towards|look towards) (me|us)": face
  "give (them|him|her) a (quick|short|brief|good|) (look|glance)": face
  "(take|have) a (quick|short|brief|good|) look at (him|her|them)": face
  keep your eyes on: face
  keep your eye on: face
  keep looking at: face
  keep facing: face
  stare at: face
  look towards: face
  look toward: face
  turn towards: face
  turn toward: face
  turn to: face
  point at: face
  point towards: face
  point toward: face
  say hi to: greet
  welcome: greet
  acknowledge: greet
  start at: go
  start from: go
  start off at: go
  begin at: go
  begin from: go
  back away: back up
  back away from: back up
  move away from: back up
  step away from: back up
  step back: back up
  pull back: back up
  go backwards: back up
  move backwards: back up
  drive backward: back up
  go forward: move forward
  head forward: move forward
  inch forward: move forward
  nudge forward: move forward
  creep forward: move forward
  edge forward: move forward
  get closer to: approach
  # more verbs of motion people use: each stands for a contract verb (a direction after one, "forward",
  # "backwards", "back a bit", makes it a straight drive); "stand at X" is going there and staying
  scoot: move
  shuffle: move
  creep: move
  edge: move
  inch: move
  nudge: move
  trundle: move
  glide: move
  coast: move
  ease: move
  slide: move
  sit at: wait
  sit by: wait
  sit near: wait
  meet: greet
  stroll: go
  amble: go
  saunter: go
  hurry: go
  rush: go
  dash: go
  jog: go
  trot: go
  zoom: go
  hop over to: go
  nip over to: go
  nip to: go
  set off for: head
  set off to: go
  set out for: head
  make for: head
  pull up at: end at
  pull up by: end at
  stand at: wait
  stand near: wait
  stand next to: wait
  stand outside: wait
  stand in front of: wait
  position yourself at: wait
  position yourself by: wait
  position yourself near: wait
  station yourself at: wait
  station yourself by: wait
  post yourself at: wait
  post yourself by: wait
  plant yourself at: wait
  take up position at: wait
  take up a position at: wait

# What the contract's own hint verbs (and the phrases above) mean beyond "use that skill".
senses:
  patrol: patrol
  tour: tour
  visit: visit
  return: return
  come back: return
  go back: return
  head back: return
  get back: return
  end at: finish
  finish at: finish
  look around: search
  scan: search
  sweep: search
  pan: pan
  turn around: half_turn
  greet: greet
  approach: approach

# A verb of motion followed by one of these drives straight instead of to a waypoint.
forward_words: [forward, forwards, ahead]
backward_words: [backward, backwards]

# Ways of saying stop (the robot stands still; a stop never resumes what it interrupted).
stop:
  - stop
  - stop where you are
  - stop right there
  - stop driving
  - stop moving
  - stop the patrol
  - stop patrolling
  - halt
  - freeze
  - hold still
  - stay still
  - stand still
  - stay put
  - stay where you are
  - stay stopped
  - stay there
  - remain still
  - remain where you are
  - keep still
  - drop the patrol
  - abandon the patrol
  - end the patrol
  - break off the patrol
  - give up the patrol
  - call it off
  - call it a day

# Ways of saying give up: the end of a retry ("if it still fails, give up and come home") or of a
# patrol ("quit patrolling and keep your eyes on them"); read as a stop, never as a step of its own.
give_up:
  - give up
  - give up on it
  - give up on that
  - give up on this
  - give up on them
  - give up on the patrol
  - give up the patrol
  - give up trying
  - give it up
  - quit
  - quit it
  - quit trying
  - quit the patrol
  - quit the round
  - quit the tour
  - stop trying
  - stop the round
  - stop the tour
  - forget it
  - forget about it
  - forget that
  - abort
  - abort the patrol
  - abort the mission
  - abandon it
  - abandon the attempt
  - call it quits
  - bail out

# A class that is no reason to react: "don't stop for people", "do not wait for anyone" (a plain drive,
# no person handling; a reaction to the same class elsewhere in the command is a contradiction).
ignore:
  - do not stop for
  - do not pause for
  - do not wait for
  - do not wait on
  - do not halt for
  - do not slow down for
  - do not react to
  - do not worry about
  - do not mind
  - do not bother about
  - never stop for
  - never pause for
  - never wait for
  - no need to stop for
  - no need to pause for
  - no need to wait for
  - no stopping for
  - no waiting for
  - no pausing for
  - without stopping for
  - without pausing for
  - without waiting for
  - ignore
  - ignoring
  - pay no attention to
  - paying no attention to
# Keeping on driving, said as a negation ("go to the elevator and don't stop, even if ..."): no step, and
# no stop or pause may be asked for elsewhere in the command.
keep_going: [do not stop, do not pause, do not halt, do not slow down, never stop, never pause, without stopping,
             without pausing, no stopping, no pausing, do not stop moving, do not stop driving]
# In front of a condition that changes nothing: "keep driving *even if* somebody is around".
concessive: [even if, even when, even though, even while, whether or not, regardless of whether, no matter whether,
             no matter if]

# Not giving up: "keep trying to reach the elevator, don't give up" (attempts until it works, unless a number
# of them is said).
persist: [do not give up, never give up, do not quit, do not stop trying, never stop trying, keep at it,
          do not give up on it, never give up on it]
# No more attempts after a failure: "if that doesn't work, don't try again, just come home".
no_retry: [do not try again, do not retry, no retries, no retrying, do not keep trying, do not bother trying again,
           no second try, no second attempt, without retrying, without trying again]

# Ways of saying resume what was interrupted.
resume:
  - carry on
  - carry on with the patrol
  - continue
  - continue the patrol
  - continue on
  - continue your patrol
  - continue with the patrol
  - continue driving
  - keep going
  - keep on going
  - keep moving
  - keep driving
  - move on
  - moving on
  - resume
  - resume the patrol
  - resume driving
  - get going again
  - go on
  - pick up where you left off
  - go back to the patrol
  - go back to patrolling
  - get back to the patrol
  - then continue

# Resuming with what is resumed or from where: "pick the round up where you left off", "carry on from
# where you stopped", "get back to patrolling" (a head alone is only a resume as listed above).
resuming:
  heads: [resume, continue, carry on, go on, keep going, pick up, pick, take up, get back to, go back to, return to,
          get on with, go on with, carry on with, continue with, restart, start up]
  # heads that need "up" somewhere ("pick it up again"): "pick" alone is picking something
  needs_up: [pick, take]
  objects: [it, that, this, patrolling, touring, driving, moving, going, what you were doing, where you were going,
            your work, the job, the task, the thread]
  tails: [where you left off, from where you left off, where you left it, where you stopped, from where you stopped,
          where you paused, from where you paused, where you were, from where you were, from there, from that point,
          from the same point, at the same point, where it stopped, from where it stopped, again, up again,
          right away, once more]

# Ways of saying try the same thing again (a retry of the last drive that failed).
retry:
  - try again
  - retry
  - have another go
  - give it another go
  - give it another try
  - have another try
  - take another shot
  - attempt it again
  - try once more
  - try it again
  - go again
  - give it another shot

# Ways of saying "do it all again" (what to repeat is said by the words after: the next visitor,
# N times, forever).
repeat:
  - "(do it|do that|do the same|the same|that|it|) (one more time|once more|once+more) (the same|)"
  - do it again
  - do it all again
  - do that again
  - do this again
  - do the whole thing again
  - start over
  - start again
  - repeat
  - repeat that
  - repeat it
  - repeat this
  - do that
  - do it
  - do this
  - run it
  - run that
  - run it again
  - run through it
  - go through it
  - go through it again
  - do the same
  - do the same again
  - go back to watching
  - go back to waiting
  - back to watching
  - return to watching
  - keep doing that
  - keep doing it
  - over and over
  - on repeat

# "... for the next one": the repetition goes on for each new visitor (forever).
next_one:
  - the next one
  - the next person
  - the next visitor
  - the next guest
  - the next arrival
  - the next
  - each new visitor
  - every new visitor

# Forever: "keep patrolling", "patrol forever".
forever: [forever, continuously, indefinitely, nonstop, non-stop, endlessly, all day,
          all the time, constantly, "(in|on) (a|) (loop|loops)", round and round, over and over, on repeat,
          until further notice, until i say stop, until i tell you to stop,
          until i say so, until told otherwise, until told to stop, until i call you back, until stopped]
# Part of a way: no skill drives part of the way to a waypoint (refused, quoted).
partial: [halfway, half-way, partway, part-way, midway]

# Nouns of a tour: "do 3 laps", "the usual route", "one round = A, B".
tour_nouns: [sweep, sweeps, tour, tours, route, routes, round, rounds, lap, laps, loop, loops, circuit,
             circuits, patrol, patrols, pass, passes, run, runs, out-and-back, round-trip, trip, trips,
             rotation, rotations, check, checks, inspection, inspections, walkthrough, walkthroughs, beat]
# The whole map, as a scope: "every waypoint", "the whole floor".
everywhere:
  - every waypoint
  - all waypoints
  - all the waypoints
  - all of the waypoints
  - each waypoint
  - every stop
  - all stops
  - all the stops
  - every point
  - every place
  - all places
  - all the places
  - every location
  - all locations
  - everywhere
  - the floor
  - the whole floor
  - the entire floor
  - this floor
  - the building
  - the whole building
  - the map
  - the whole map
  - the whole place
  - the place
  - everything
# Words after a scope that restate it ("every waypoint *on this floor*").
scope_tails: [on this floor, on the floor, on the map, in the building, here, around here]

# Words that may stand between a determiner and a waypoint without naming another place ("the usual
# lab"); any other ("the *side* entrance") is a place the map does not name, refused.
place_modifiers: [usual, same, normal, regular, whole, entire, very, good, old, familiar]
# Heads that follow a part of a waypoint name: "the west end" (hallway_west), "the lab one".
place_heads: [end, ends, side, sides, one, ones, part, area, spot, point, waypoint, waypoints, bit, corner, door, doors]
# Heads that make one word of a waypoint name that waypoint ("the west end"); other heads name a region.
part_heads: [end, ends, one]
# Words for the robot's start: "come back to where you started".
start_refs:
  - "(the|that) (place|spot|point|position) (where|) you (are|are now|were|started|began|start|are standing|are standing now)"
  - where you started
  - where you start
  - where you began
  - where you begin
  - where you were
  - where you are now
  - where you are
  - your starting point
  - your starting position
  - your starting spot
  - your start
  - the starting point
  - the starting position
  - the start point
  - your original position
  - your original spot
  - the spot you started from
  - the place you started
  - here
  - right here
# Words for the place before the current one in the plan.
previous_refs: [the previous stop, the previous waypoint, the previous place, the last stop, the last place,
                the last waypoint, where you were before, the one before]
# Words for the first stop of the plan: "then back to the first place".
first_refs: ["(the|that) first (place|stop|waypoint|spot|one|location)", the place you went first, where you went first]
# "there": the place last named.
there_refs: [there, over there, that place, that spot, the same place, the same spot]
# The bare destination "back": where the trip began.
back_words: [back]

# Exclusion: the places after these are not visited.
exclude:
  - skip
  - skipping
  - leave out
  - leaving out
  - omit
  - except
  - except for
  - excepting
  - excluding
  - exclude
  - but not
  - and not
  - not
  - apart from
  - other than
  - aside from
  - besides
  - without
  - avoid
  - avoiding
  - stay away from
  - keep away from
  - steer clear of
  - everywhere but
  - everywhere except
  - all but
  - anywhere but
  - do not bother with
  - do not bother going to
  - do not bother visiting
  - do not go to
  - do not go near
  - do not visit
  - do not stop at
  - do not stop by
  - do not drive to
  - do not head to
  - do not include
  - never go to
  - no need to go to
  - no need to visit
  - forget
  - forget about
  - pass on
  - bypass
  - cut
  - drop
# "On the second lap ..." scopes an exclusion to one lap.
lap_nouns: [lap, round, loop, pass, time, circuit, trip, run]
ordinals: {first: 1, second: 2, third: 3, fourth: 4, fifth: 5, sixth: 6, seventh: 7, eighth: 8, ninth: 9,
           tenth: 10, last: -1, final: -1}

# Staying where it is: "don't drive anywhere", "just turn in place".
# "... the kitchen entrance and then the lab, doing a full turn at each": the action after every stop of
# the tour just said, not once at the end.
# A stop made during the drive just said ("..., stopping at the vending machine on the way").
on_the_way: [on the way, on your way, along the way, on the way there, en route]
# What a duration does when it has run ("until two minutes *pass*", "till 30 seconds *are up*").
duration_passes: ["(pass|passes|elapse|elapses)", "(have|has) passed", "(are|is) (up|over)", "(go|goes) by",
                  have gone by, run out]
# The stops said in the opposite order ("visit A, B and C, in reverse order").
reverse_order: ["(in|) (reverse|the reverse|opposite|the opposite|backwards|backward|inverse|the inverse) order",
                "(in|) (reverse|the reverse|the opposite order)", "the other way round", "the other way around"]
at_each: [at each, at each one, at each stop, at every stop, at each of them, at both, at both of them,
          at each place, at each waypoint, at each of those, at every one, at every place, at each of the stops,
          everywhere you stop, wherever you stop, at each point]

in_place: [in place, on the spot, on the same spot, where you are, where you stand, without moving,
           without driving, standing still, in one place, right here]
stay_in_place: [do not drive anywhere, do not move anywhere, do not go anywhere, do not leave, do not drive,
                do not move, no driving, stay in place, stay on the spot, do not wander off,
                "no (more|further) (driving|moving|motion)", "(do not|never) (drive|move|go) (any|) (further|farther)"]
# Not going on after the reaction: "no need to carry on".
no_resume: [no need to carry on, no need to continue, do not carry on, do not continue, do not resume,
            no need to go on, no need to keep going, do not keep going, forget the rest, do not go on,
            no need to carry on to, do not carry on to, no need to continue to, do not continue to,
            never mind the rest]

# Conditions: what follows "if", "when", "until", "once", "whenever" ...
# Who or what is seen; a detection class or a pronoun for one comes from the contract.
see_verbs: [see, spot, notice, detect, meet, catch sight of, come across, run into, bump into, find,
            encounter, sight, spy, pick up, get eyes on, lay eyes on, observe, recognise, recognize,
            identify, discover, have spotted, have seen, have found, see anyone, spotted, seen, found]
# Predicates of a class subject that say it is (now) seen: "someone shows up".
appear:
  - steps in front of you
  - walks in front of you
  - comes in front of you
  - moves in front of you
  - steps into your path
  - steps into your way
  - steps in your way
  - steps into the way
  - walks into your path
  - shows up
  - show up
  - showed up
  - appears
  - appear
  - appeared
  - arrives
  - arrive
  - arrived
  - comes
  - come
  - comes by
  - come by
  - comes along
  - comes in
  - comes up
  - comes over
  - comes near
  - comes close
  - comes into view
  - come into view
  - comes into sight
  - turns up
  - shows
  - turn up
  - turned up
  - walks up
  - walks up to you
  - walk up
  - walks by
  - walks past
  - walks in
  - passes by
  - passes
  - goes by
  - approaches
  - gets close
  - gets near
  - enters
  - is in view
  - is in sight
  - is visible
  - is there
  - is around
  - is nearby
  - is close
  - is in the way
  - is in your way
  - is in front of you
  - is in your path
  - is blocking you
  - is blocking the way
  - is detected
  - is spotted
  - is seen
  - pops up
  - steps in
  - steps up
  - crosses your path
  - crosses in front of you
  - blocks your path
  - blocks the way
  - blocks you
  - blocks your way
  - is blocking your way
  - gets in the road
  - gets in front of you
  - stands in front of you
  - is blocking your path
  - is in the corridor
  - is nearby
  - is close by
  - gets in the way
  - gets in your way
  - stands in the way
  - is standing there
  - is waiting
  - are there
  - are in view
  - are in the way
  - stays
  - remains
  - stays there
  - stays in view
  - remains in view
  - stays in sight
  - remains in sight
  - stays around
  - sticks around
  - hangs around
  - is still there
  - does
  - do
# "there is X in your way": a class (or none) after "there is/are".
there_is: [there is, there are, there is still, there are still, there still is, there still are]
in_the_way: [in the way, in your way, in front of you, in your path, on your path, ahead of you, blocking you,
             blocking the way, blocking your path, in the corridor]
# Predicates that say the seen one has left: "until they leave".
leave:
  - leave
  - pass
  - pass by
  - go past
  - walk past
  - go by
  - leaves
  - left
  - have left
  - has left
  - are gone
  - is gone
  - have gone
  - has gone
  - are gone again
  - go
  - go away
  - goes away
  - walk away
  - walks away
  - walk off
  - walks off
  - move on
  - moves on
  - have moved on
  - has moved on
  - move away
  - moves away
  - have moved
  - disappear
  - disappears
  - are out of sight
  - is out of sight
  - are out of view
  - leave the view
  - leaves the view
  - get out of the way
  - gets out of the way
  - are out of the way
  - is out of the way
  - pass
  - have passed
  - clear the way
  - are no longer there
  - is no longer there
  - are no longer in view
  - move
  - moves
  - step aside
  - steps aside
  - move aside
  - moves aside
# A drive that failed: "if you can't get through", "after three failed tries".
fail:
  - "(can not|could not|do not|did not|will not|fail to|failed to|are unable to|were unable to|can not even) (get through|make it|get there|reach it|reach|get to it|get past|get in|get by|get to the end)"
  - "(are not|were not) there (by then|by+then|in time|yet)"
  - "(do not|did not) (get there|make it|get through) in time"
  - run out of time
  - "(the|) time (runs|ran|is) (out|up)"
  - "(fail|fails|failed|fails again|still fails|keeps failing|keeps on failing|continues to fail|goes on failing)"
  - "(does not|did not|do not|will not|still will not|still does not|still did not) (work|go through|succeed|pan out) (the+first+time|first time|at first|)"
  - "(fails|failed) (the+first+time|first time|at first)"
  - "(is|are|get|gets|got|become|becomes|is still|are still|get|end up) (blocked|stuck|obstructed|jammed|in trouble|aborted|cancelled|canceled|interrupted)"
  - "(aborts|is aborted|gets aborted|errors out|times out|gives up)"
  - "(is|is still) (not reachable|unreachable|not accessible|inaccessible|no good|closed off)"
  - "can not be (reached|accessed)"
  - "(all fail|they all fail|all of them fail|both fail|they both fail|both of them fail|both attempts fail|both tries fail)"
  - get through
  - make it
  - get there
  - reach it
# Subjects a failure is said of.
fail_subjects: [it, that, this, the trip, the drive, the attempt, the attempts, they, they all, all of them, both,
                both of them, both tries, both attempts,
                those, navigation, the navigation, you, "(the|your) (way|path|route|passage|corridor|hallway)"]
# "until you succeed": the drive before is tried until it works.
succeed: [you succeed, you make it, you get there, it works, you reach it, you have made it, you are there,
          it succeeds, you manage, you manage it]
# Verbs that turn by a quarter when a direction is said without an angle ("turn left").
quarter_turn_verbs: [turn, pivot, swivel, veer]
# The plan is done / the time is up.
done:
  - you are finished
  - you are done
  - you finish
  - you have finished
  - you are through
  - that is done
  - that is finished
  - it is done
  - you get there
  - you arrive
  - you are there
  - you have arrived
  - you are back
  - the time is up
  - the time up
  - time is up
  - time up
  - the time runs out
  - time runs out
  - the time has passed
  - the time is over
  - that time is up
  - you have done that
# "in that time", "by then": the time limit of the wait before.
in_that_time: [in that time, in time, by then, by+then, within that time, in the meantime, during that time,
               in that window, meanwhile, before the time is up, before time runs out]

# Quantities.
numbers: {zero: 0, one: 1, two: 2, three: 3, four: 4, five: 5, six: 6, seven: 7, eight: 8, nine: 9,
          ten: 10, eleven: 11, twelve: 12, thirteen: 13, fourteen: 14, fifteen: 15, sixteen: 16,
          seventeen: 17, eighteen: 18, nineteen: 19, twenty: 20, thirty: 30, forty: 40, forty-five: 45,
          fifty: 50, sixty: 60, ninety: 90, a hundred: 100, hundred: 100, a: 1, an: 1, single: 1,
          a couple of: 2, a couple: 2, couple of: 2, a pair of: 2, a few: 3, few: 3, several: 3,
          half a: 0.5, half an: 0.5, a half: 0.5, one and a half: 1.5, a dozen: 12}
multiples: {once: 1, twice: 2, thrice: 3}
units:
  seconds: [second, seconds, sec, secs, s]
  minutes: [minute, minutes, min, mins]
  hours: [hour, hours, hr, hrs]
  metres: [metre, metres, meter, meters, m]
  centimetres: [centimetre, centimetres, centimeter, centimeters, cm]
  degrees: [degree, degrees, deg]
  radians: [radian, radians, rad, rads]
  times: [time, times, x, turn, turns, spins, circles, full turns]
  laps: [lap, laps, round, rounds, loop, loops, circuit, circuits, pass, passes, cycle, cycles, sweep, sweeps, tour, tours,
         patrol, patrols, run, runs, rotation, rotations, out-and-back, out-and-backs, round-trip, round-trips,
         trip, trips]
  tries: [try, tries, attempt, attempts, go, goes, shot, shots, failure, failures]
# Durations and distances said without a number.
vague:
  a moment: {seconds: 3}
  a sec: {seconds: 1}
  a bit: {seconds: 2, metres: 0.5}
  a little: {seconds: 2, metres: 0.5}
  a little bit: {seconds: 2, metres: 0.5}
  a tad: {metres: 0.3}
  a touch: {metres: 0.3}
  slightly: {metres: 0.3}
  a while: {seconds: 30}
  a short while: {seconds: 10}
  a few seconds: {seconds: 3}
  a quarter of a minute: {seconds: 15}
  briefly: {seconds: 3}
  for a moment: {seconds: 3}
# "up to 20 seconds", "2 tries max": an upper bound (a time limit, the most attempts).
bound: [up to, no longer, at most, max, maximum, tops, no more than, no longer than, not more than, not longer than,
        within, in under, under, or less, at the most, limit, a limit of, at max, you have got, you have,
        you get, you only have, you have only got, you have only,
        "(do not|don't|never) (spend|take|use) (more|longer) than", "(spend|take|use) no (more|longer) than",
        "(take|spend) at most", "give (it|yourself|up) (after|)"]
# "three attempts in total" counts all of them, "two more" counts the extra ones.
total: [in total, in all, all together, altogether, total, all told, overall]
more: [more, again, extra, additional, another]
# "backing up each time": a recovery after every failed attempt.
each_time: [each time, every time, after each failure, after every failure, between tries, between attempts,
            "whenever it fails", "each time it fails",
            in between]
# How an activity repeats while it waits for a detection.
periodic: [every so often, periodically, from time to time, now and then, now and again, every now and then,
           every few seconds, occasionally, at intervals, every once in a while, on and off, intermittently]
pan: [left and right, right and left, back and forth, side to side, from side to side, to and fro,
      back and forward]
# Compass directions: "head east to the elevator" is the way there (the place is the goal); without a
# place no skill drives in a compass direction.
# Verbs of searching a place for something ("check the vending machine for a backpack"): go there
# and look for it.
search_place_verbs: [check, inspect, search, scan, examine, sweep]
# Words people use for a word of the map's names ("the east end of the hall"): read as that word.
name_word_synonyms: {hall: hallway, halls: hallways}
compass: [north, south, east, west, northeast, northwest, southeast, southwest, north-east, north-west,
          south-east, south-west, northward, northwards, southward, southwards, eastward, eastwards, westward,
          westwards, northbound, southbound, eastbound, westbound]
directions:
  left: [left, counterclockwise, to the left, leftwards, anticlockwise]
  right: [right, clockwise, to the right, rightwards]
speeds:
  slow: [slowly, slow, gently, carefully, gradually, leisurely, at a slow pace, really slowly, very slowly, nice and slow]
  fast: [fast, quickly, rapidly, at speed]
# The robot's own English defaults for what a phrase leaves open (rad/s, seconds, metres).
defaults:
  slow_turn: 0.3
  fast_turn: 0.8
  full_turn: 6.28
  half_turn: 3.14
  quarter_turn: 1.57
  pan_angle: 1.0
  pan_speed: 0.4
  sweep_speed: 0.6
  sweep_pause_s: 2.0
  pause_s: 2.0
  brief_face_s: 3.0
  forward_m: 1.0
  backup_m: 0.5
  recovery_wait_s: 2.0
  guard_wait_attempts: 20
  retries_when_unsaid: 2

# Nouns for people: they name the contract's person class (the class its aliases "someone",
# "people" stand for), as its own aliases do.
person_nouns: [man, men, woman, women, guy, guys, lady, ladies, gentleman, colleague, colleagues, coworker,
               coworkers, co-worker, courier, delivery guy, delivery person, postman, kid, kids, child, children,
               student, students, customer, customers, staff member, employee, employees, boss, worker, workers,
               passer-by, passerby, pedestrian, pedestrians, stranger, strangers, individual, folks, newcomer,
               newcomers, intruder, intruders, client, clients, resident, residents, member,
               members, colleague of mine, new hire, technician, cleaner, janitor, security guard, officer,
               doctor, nurse, teacher, professor, researcher, researchers, human, humans, human being]

# Every person, one after another ("greet everyone who comes in"): the contract's person class, each one.
everyone: [everyone, everybody, every single person, each and every person, all comers]

# Pronouns: who or what they stand for (a detection class said before, a place said before).
pronouns:
  person: [them, they, him, he, her, she, that person, this person, the person, the visitor, whoever, whomever]
  thing: [it, that, this, the thing, one]
  place: [there, it]

# Capabilities a navigation robot may lack: a request with one of these words is refused unless a
# skill's hint verbs cover it. `verbs` count in command position of a command, `words` anywhere.
capabilities:
  speech:
    verbs: [say, tell, ask, speak, talk, announce, sing, shout, yell, call out, whisper, chat, reply, answer,
            let me know, let them know, let us know, inform, remind, explain, introduce yourself, greet them by name,
            play, beep, honk, report back]
    words: [hello, loudspeaker, speaker, message for]
  manipulation:
    verbs: [pick up, pick, grab, bring, fetch, carry, deliver, hand, hand over, give me, put, place, drop off,
            wheel, push, pull, drag, lift, lower, hold up, collect, retrieve, pass me, take it, take them,
            move the chair, move the backpack, throw, toss, load, unload, pack, clean, tidy, mop, wipe, plug, unplug, charge, buy, pay, get me, stack, set down, drop it]
    words: [gripper, arm]
  doors:
    verbs: [open, close, shut, unlock, lock, hold the door, hold the doors, knock, ring]
    words: [door, doors, doorbell, gate]
  elevator:
    verbs: [call the elevator, call the lift, ride, press, push the button, take the elevator, take the lift,
            use the elevator, use the lift, hold the elevator]
    words: [button, buttons, elevator button]
  other floors:
    verbs: [climb, go upstairs, go downstairs, take the stairs, walk up the stairs, go up the stairs,
            go down the stairs, walk down the stairs]
    words: [upstairs, downstairs, second floor, third floor, fourth floor, fifth floor, first floor, ground floor,
            top floor, next floor, another floor, other floor, floor above, floor below, basement, roof, rooftop,
            up there, level two, level three, 2nd floor, 3rd floor, 1st floor, 4th floor]
  following a person around:
    verbs: [follow, chase, escort, accompany, tail, shadow, go after, walk with, lead the way for]
    words: []
  counting:
    verbs: [count, tally, keep count]
    words: [how many, number of people]
  pictures and messages:
    verbs: [photograph, snap, film, record, email, text, send, message, call me, phone, notify, alert, ping,
            take a picture, take a photo, take a video, take pictures, take photos, upload, stream]
    words: [picture, pictures, photo, photos, video, snapshot, email, phone, camera roll, screenshot]
  switching things on or off:
    verbs: [turn on, turn off, switch on, switch off, dim, light up]
    words: [light, lights, lamp, lamps, projector, printer, heating, air conditioning, thermostat]
  gestures:
    verbs: [wave, wave at, wave to, nod, bow, salute, shake hands, high-five, high five, give a thumbs up]
    words: [wave, handshake, high five, thumbs up, a nod, a bow, a salute]
  charging or docking:
    verbs: [dock, recharge, go charge, plug yourself in]
    words: [charger, charging station, dock]
# Phrases that look like a missing capability but are not (masked before the capability check).
idioms: [carry on, carry on with, call it a day, call it off, follow with the camera, follow them with the camera,
         follow him with the camera, follow her with the camera, follow them with your camera, take a trip,
         take a drive, take a look, take a look around, turn on the spot, turn around, open space, in the open,
         follow up, pick up where you left off, hold your position, hold position, hold still, give it,
         give them, give him, give her, pass by, passes by, walks past, drop by, drop in, stop by,
         drop the patrol, back and forth, keep an eye, take another shot, to say hi, to say hello,
         to say hi to them, to say hello to them, as a greeting, by way of greeting, say hi by, say hello by,
         says they, said they, says that, said that, says he, says she, said he, said she, told me, tells me]

# Verbs in the past tense that mark a remark about the world ("someone left their bag by the lab").
statement_verbs: [is, are, was, were, has, have, had, will, would, can, could, should, must, may, might, does,
                  did, do, got, gets, left, lost, dropped, forgot, forgotten, loves, likes, said, says, thinks,
                  think, know, knows, need, needs, want, wants, expect, expects, am, been, went, came, moved,
                  broke, looks, seems, seemed, keeps, usually, always, never, often, sometimes, often]
# Subjects of a remark.
remark_subjects: [i, we, they, he, she, it, my, our, their, his, her, its, there, somebody, someone, everyone,
                  everybody, nobody, people, the, this, that, these, those]

# "try to get to the elevator": the drive is an attempt (a count after it counts attempts).
attempt: [try to, try and, attempt to, see if you can, make an attempt to, try, attempt, have a go at, have a try at]
# "give it 5 seconds" (a time limit for the wait) / "give it two goes" (attempts).
allow: [give it, give them, give him, give her, allow it, allow them, give that, give yourself]
# Words a tour noun's modifiers may be ("the usual east route", "a full sweep").
tour_modifiers: [full, whole, usual, normal, regular, standard, complete, quick, short, long, entire, same,
                 patrol, morning, evening, night, daily, east, west, north, south, little, big, final, last, first,
                 single, double, extra, little, proper, thorough]
# In front of a definition of a tour: "one round = A, B", "each lap: ...".
definition_words: [one, each, a, every, the]
# The verb of a definition: "each round *goes* A, then B", "one lap *is* the lab and the kitchen".
definition_verbs: [goes, go, is, are, covers, cover, consists of, consist of, means, includes, include, takes in,
                   runs, run, visits, visit, equals, looks like, should be, will be, should go, will go, has, goes to,
                   is made of, comprises]
# Prepositions of place: the noun after one is a destination, a station, a source or a scope.
place_prepositions: [to, at, by, near, from, into, toward, towards, past, via, between, beside, outside, inside,
                     in front of, next to, over to, up to, round to, around to, of, in, "on", along, through, onto]
