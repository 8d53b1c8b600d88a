# The English the intent check reads (console/agent/intent.py): knowledge of the language, not of
# any robot or world. Names of places and things come from the contract's vocabulary and aliases;
# the skills' verbs from the contract's hints. Phrases are written as the normalizer leaves them
# (lower case, "don't" -> "do not", "there's" -> "there is").

# Words that end a negation's scope, a role's search or a clause.
clause_words: [then, but, so, if, unless, until, till, when, whenever, before, after, while, because,
               once, otherwise, else, whether, instead, also]
sentence_ends: [".", "!", "?", ";", ":", ",", "(", ")", "-", "->"]

# A negation that excludes what follows it (a place, an object, or the skill of its verb).
negations:
  - do not
  - never
  - not
  - without
  - avoid
  - avoiding
  - skip
  - skipping
  - except
  - except for
  - excluding
  - other than
  - anything but
  - everything but
  - anywhere but
  - everywhere but
  - anyplace but
  - all but
  - apart from
  - instead of
  - rather than
  - stay away from
  - stay out of
  - keep away from
  - keep out of
  - scratch
  - forget about
  - never mind
  - cancel
  - leave out
  - omit
  - omitting
# "leave X alone", "leave X where it is": X is excluded.
leave_alone: [alone, where it is, where they are, as it is, as they are, in place, untouched]
# A negation that only says something is not needed ("no need to go to the kitchen"): what follows is
# not required, and not forbidden either.
weak_negations: [no need to, do not need to, do not have to, need not, no need for, not necessary to,
                 do not bother to, do not bother going to, no point in, not needed]
# A negation of where to put something ("not in the fridge"): it rules out putting it there, not
# going there (the thing may have to be fetched from there).
placement_prepositions: [in, "on", at, into, onto, inside]
# After these an object only says where something is ("wherever the bread is kept").
relative_words: [where, wherever, whereever]
# A statement about a thing ("the bread is stale"): the thing is not one to handle by its mention.
statement_verbs: [is, are, was, were, has, have, had, lost, left, dropped, forgot, seems, looks]
# A reference by position to names said before ("the last of them", "scratch the second one"):
# which of those names count is not read, so none of them is required.
ordinal_references: [the first one, the second one, the third one, the last one, the other one,
                     the first of them, the second of them, the third of them, the last of them,
                     the first of those, the second of those, the last of those, the former, the latter,
                     the middle one, the first two, the last two]
# A negation directly after one of these is a statement or a question, not an order ("the bread is
# not in the pantry", "if it is not there", "whether or not"): it excludes nothing.
statement_before_not: [is, are, was, were, am, be, been, does, did, has, have, had, if, or, whether, why, could, would]
# A statement that something is absent ("there is no soda in the pantry"): what follows is neither
# required nor excluded.
absent: [there is no, there are no, there is not, there are not, is no, are no, no more]
# Negated verbs that turn the negation around ("do not forget to go to the office").
cancel_negation: [forget, fail, miss, neglect, hesitate, only, just, also, even]
# Negated verbs that say nothing a tree could show ("do not worry", "without dropping it"): the
# negation excludes nothing, whatever follows.
idle_negation: [worry, hurry, rush, mind, bother, panic, drop, spill, break, bump, crash, knock, hit, damage,
                hesitate, scare, startle, touch anything, fall, tip]
# Negated verbs that exclude nothing when no name follows ("do not stop until ...", "do not go yet").
vague_negation: [be, go, stop, wait, take long, delay, linger, move, leave, come]
# These take a destination after them.
destination_prepositions: [to, into, onto, toward, towards, inside]
source_prepositions: [from, "off", out of]
# An object after these is a landmark, not a thing to handle ("put it next to the soda").
landmark_prepositions: [next to, beside, near, behind, in front of, close to, alongside, under, above, below,
                        on top of, besides]

# The last place of the command (the last one the robot drives to).
end_markers: [finally, lastly, end up, end at, end in, finish at, finish in, ending at, ending up, ending in,
              and end, wind up, in the end, at the end, to finish, stay there at the end]
end_marker_not_before: [of]
# The operator's own place ("I am in the office"), and words that make it a destination.
operator_place: [i am in, i am at, i am by, i am near, i will be in, i will be at, i am waiting in,
                 i am waiting at, i am sitting in, i am sitting at, i am over in, i am over at, i am in the,
                 i am currently in, i am currently at, i am still in, i am still at, meet me in, meet me at,
                 find me in, find me at]
operator_wants: [bring me, to me, give me, fetch me, get me, hand me, for me, bring it back to me, back to me,
                 meet me, come to me, come find me, find me]
# The robot's own place, read from its world state.
robot_place: [back here, return here, where you started, where you began, back to where you are,
              back to where you were, your starting point, the starting point, your starting position,
              your starting spot]

# Phrases in which a word that is also an alias names nothing ("to start, go to the lab").
not_names: [to start, to start with, for a start, start by, start with, pop over, pop by, pop into, pop in,
            pop out, lift off, to begin, take a seat, have a seat, on the start]

# Numbers.
numbers: {zero: 0, one: 1, two: 2, three: 3, four: 4, five: 5, six: 6, seven: 7, eight: 8, nine: 9, ten: 10,
          eleven: 11, twelve: 12, thirteen: 13, fourteen: 14, fifteen: 15, sixteen: 16, seventeen: 17,
          eighteen: 18, nineteen: 19, twenty: 20, thirty: 30, forty: 40, fifty: 50, sixty: 60, ninety: 90,
          hundred: 100, a couple of: 2, a pair of: 2, a few: 3, half a: 0.5, half an: 0.5, a half: 0.5, an: 1, a: 1}
# Words that need a number (the article "a" alone is not a count of anything but a unit).
article_numbers: [a, an, half a, half an, a half]
repeat_words: {twice: 2, thrice: 3, two times: 2, three times: 3}
# Nouns that make a number a repetition.
repeat_nouns: [time, times, lap, laps, round, rounds, loop, loops, cycle, cycles, pass, passes, try, tries,
               attempt, attempts, circuit, circuits, go, goes, trip, trips]
# Words that ask for every one of a kind.
all_words: [all, every, each, all of the, all the, every single, each and every]
both_words: [both, both of the, both the]
# Words between a number and the thing counted ("two pieces of waste", "three cans of soda").
count_fillers: [of, the, piece, pieces, can, cans, bottle, bottles, bag, bags, packet, packets, box, boxes,
                item, items, bit, bits, loaf, loaves, slice, slices, more, extra, other, different, separate]

# Units.
seconds: {second: 1, seconds: 1, sec: 1, secs: 1, s: 1, minute: 60, minutes: 60, min: 60, mins: 60,
          hour: 3600, hours: 3600, hr: 3600, hrs: 3600, h: 3600, millisecond: 0.001, milliseconds: 0.001,
          ms: 0.001}
metres: {metre: 1, metres: 1, meter: 1, meters: 1, m: 1, centimetre: 0.01, centimetres: 0.01, centimeter: 0.01,
         centimeters: 0.01, cm: 0.01, foot: 0.3048, feet: 0.3048, ft: 0.3048}
degrees: [degree, degrees, deg]
# A wait of no stated length ("wait a moment"): it still needs a wait in the tree.
wait_verbs: [wait, pause, hold on, linger, stand by, stay put, hang on, rest, idle]
vague_durations: [a moment, a bit, a while, a little, a little while, a sec, a second, briefly, momentarily,
                  for a bit, for a moment, for a while, a short while, some time, a few seconds, a few moments]

# Conditions that need a check in the tree (a fallback, a condition, a perception skill, a decorator).
conditions: [if, only if, unless, until, till, in case, as soon as, whenever, every time, each time, provided,
             assuming, within, as long as, while]
condition_not_after: [or not]
# Politeness that looks like a condition ("if you can"): read as nothing.
polite_conditions: [if you can, if you could, if possible, if you would, if you do not mind, if you please,
                    if it is ok, if that is ok, if it is okay, if that is okay, if you have time,
                    if you get a chance, if you have a moment, if you would not mind, as soon as possible,
                    as soon as you can, when you can, when you get a chance, if it is not too much trouble,
                    if you are able to]
# An else-branch: the tree needs an alternative (a fallback or an if-then-else).
alternatives: [otherwise, else, or else, failing that, if not, if that fails, if that does not work,
               if unsuccessful, if you can not, if it is not, if they are not, if there is no, if there are no,
               if nobody, if no one, if nothing, if none, in case it fails, if it fails, if you fail,
               if you do not]
# "if not" is an else-branch when one of these (or punctuation) follows it ("if not found, ...").
if_not_else: [found, there, available, present, successful, then, so, seen, spotted, visible, reachable]
# Repetition without a count: the tree needs a loop.
loops: [forever, indefinitely, repeatedly, over and over, again and again, continuously, nonstop, non stop,
        endlessly, on repeat, on a loop, in a loop, keep patrolling, keep circling, keep looping,
        keep going back and forth, keep touring]

# "whenever ...": a condition met again and again, so the tree also needs a loop.
recurring_conditions: [whenever, every time, each time]
# A return with no place named ("the vending machine and back", "then come back"): the tree must come
# back (to where it started, or to a place it already drove to).
bare_back: [and back, then back, come back, go back, head back, get back, drive back, return, and return,
            there and back]
back_followers: [afterwards, afterward, again, later, after, here, home, now, soon, straight]
back_not_after: [put, place, set, them, it, bring, give, hand, send, take, turn]
# A place said again by reference ("bring the snacks to the same place"): the last place named.
same_place: [the same place, the same spot, the same location, the same table, the same surface, same place,
             same spot]
# Phrases whose verb handles nothing ("take a look at the bread").
not_verbs: [take a look, have a look, take a peek, have a peek, get a look, take a picture]
# English verbs (beyond the contract's hints) that take a thing, and that put it down.
# Verbs after which "for me" asks for the thing itself ("get the soda for me"; not "swap them round for me").
fetch_verbs: [bring, fetch, get, grab, take, carry, hand, give, deliver, collect, retrieve, pick, find]
grasp_verbs_extra: [bring, take, fetch, grab, get, carry, move, swap, switch, throw, toss, chuck, dump, hand, give,
                    deliver, collect, retrieve, pick]
release_verbs_extra: [throw, toss, chuck, dump, stash, stick, put, place, set, leave, drop, lay, stow, store]
# Verbs of the skills that hold and release, read from the contract's hints.
grasp_verbs: [pick, pick up, grab, grasp]
release_verbs: [place, put, put down, drop, set down, release]
open_verbs: [open]

# Said of what the operator (or someone) did: the things and places there are where things are, not
# what to do. A subject ("I left it on the desk", "I already took the soda"), then a verb of placing
# or of having done it already.
tellers: [i, we, someone, somebody, he, she, they, my, our]
put_past: [put, left, placed, stuck, dropped, stored, stashed, set, kept, moved]
done_already: [took, grabbed, ate, drank, finished, used, already, threw, moved, got]
# A reason about someone else ("... so my brother can't find them"): nothing in it to exclude.
reason_words: [so, because, since, cause, cuz]
# Taking back what was just said ("put it in the pantry... no, in the fridge"): what came before
# no longer counts. The interjections count when set off by commas.
take_back: [no wait, wait no, actually no, no actually, i mean, or rather, make that, scratch that,
            on second thought, on second thoughts, change of plan, sorry i mean, no sorry]
take_back_interjections: ["no", wait, sorry, oops, nope]
# An exclusion limited to one lap ("skip the kitchen the second time", "on the last round").
lap_ordinals: [first, second, third, fourth, fifth, last, final, next, other]
lap_nouns: [time, lap, round, loop, pass, trip, run, go, circuit, tour]
