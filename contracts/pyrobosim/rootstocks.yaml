# Rootstocks: BT templates for recurring task structures. A synthesizer fills the slots and the
# robot instantiates the template; the result still goes through the gate.
#
# Template syntax (inside an ordinary PyTrees JSON tree):
#   "{{slot}}"                       a string replaced by the slot's value
#   {"$when": "slot", "node": N}     N only when the slot is true (or non-empty)
#   {"$unless": "slot", "node": N}   N only when the slot is false (or empty)
#   {"$for": "slot", "as": "name", "node": N}   N once per element of a list slot, "{{name}}" bound
# Slot types: string, bool, string_list, with the world-vocabulary classes a string must name.

rootstocks:
  detect_pick:
    description: Go to one location, optionally open it, detect the object and pick it only if it was detected.
    when_to_use: The operator names the object and exactly one place where it is.
    anti_pattern: Do not pick without the detect in front of it in the same memory sequence; a pick that is not gated by detect grabs blindly.
    slots:
      object: {type: string, vocabulary: [category, object], required: true, description: "What to pick."}
      src_loc: {type: string, vocabulary: [location, spawn], required: true, description: "Where it is."}
      open_first: {type: bool, default: false, description: "Open the location before looking (closed furniture such as a fridge)."}
    template:
      root:
        type: sequence
        name: detect_pick
        memory: true
        children:
          - {type: action, name: "go to {{src_loc}}", action: navigate, params: {target_location: "{{src_loc}}"}}
          - $when: open_first
            node: {type: action, name: "open {{src_loc}}", action: open, params: {}}
          - {type: action, name: "detect {{object}}", action: detect, params: {object: "{{object}}"}}
          - {type: action, name: "pick {{object}}", action: pick, params: {object: "{{object}}"}}

  search_pick_selector:
    description: Try each candidate location in order; at the first where the object is detected, pick it up. Fails if no candidate has it.
    when_to_use: The object may be in one of several places ("search pantry, then fridge for bread").
    anti_pattern: Do not write one sequence through all locations; a failed detect would end the whole tree instead of moving on to the next candidate.
    slots:
      object: {type: string, vocabulary: [category, object], required: true, description: "What to find and pick."}
      candidates: {type: string_list, vocabulary: [location, spawn], required: true, min_items: 1, description: "Locations to search, in order."}
      open_first: {type: bool, default: false, description: "Open each location before looking."}
    template:
      root:
        type: selector
        name: "search for {{object}}"
        memory: true
        children:
          - $for: candidates
            as: loc
            node:
              type: sequence
              name: "try {{loc}}"
              memory: true
              children:
                - {type: action, name: "go to {{loc}}", action: navigate, params: {target_location: "{{loc}}"}}
                - $when: open_first
                  node: {type: action, name: "open {{loc}}", action: open, params: {}}
                - {type: action, name: "detect {{object}} at {{loc}}", action: detect, params: {object: "{{object}}"}}
                - {type: action, name: "pick {{object}}", action: pick, params: {object: "{{object}}"}}

  search_pick_deliver:
    description: >-
      Search the candidate locations in order for the object, pick it at the first where it is
      detected, then deliver it: place it at a destination spawn, or return to a destination.
      With finish_at_destination (the default for return) the robot goes to the destination even
      when the object was not found.
    when_to_use: Fetch-and-bring errands ("search pantry, then fridge for bread; put it on the table", "... and return to dining").
    anti_pattern: Do not navigate to the destination inside the search selector, and do not place before the pick has succeeded; delivery comes after the selector, in the outer memory sequence.
    slots:
      object: {type: string, vocabulary: [category, object], required: true, description: "What to fetch."}
      candidates: {type: string_list, vocabulary: [location, spawn], required: true, min_items: 1, description: "Locations to search, in order."}
      delivery: {type: string, enum: [place, return], required: true, description: "place: put it down at destination; return: carry it to destination."}
      destination: {type: string, vocabulary: [room, location, spawn], required: true, description: "A spawn for place (table_tabletop), any place for return (dining)."}
      open_first: {type: bool, default: false, description: "Open each location before looking."}
      finish_at_destination: {type: bool, default: false, description: "Go to the destination even if the object was not found."}
    template:
      root:
        type: selector
        name: "deliver {{object}}"
        memory: true
        children:
          - type: sequence
            name: "fetch and deliver {{object}}"
            memory: true
            children:
              - type: selector
                name: "search for {{object}}"
                memory: true
                children:
                  - $for: candidates
                    as: loc
                    node:
                      type: sequence
                      name: "try {{loc}}"
                      memory: true
                      children:
                        - {type: action, name: "go to {{loc}}", action: navigate, params: {target_location: "{{loc}}"}}
                        - $when: open_first
                          node: {type: action, name: "open {{loc}}", action: open, params: {}}
                        - {type: action, name: "detect {{object}} at {{loc}}", action: detect, params: {object: "{{object}}"}}
                        - {type: action, name: "pick {{object}}", action: pick, params: {object: "{{object}}"}}
              - {type: action, name: "go to {{destination}}", action: navigate, params: {target_location: "{{destination}}"}}
              - $when: delivery == place
                node: {type: action, name: "place {{object}} at {{destination}}", action: place, params: {}}
          - $when: finish_at_destination
            node: {type: action, name: "not found: go to {{destination}}", action: navigate, params: {target_location: "{{destination}}"}}
