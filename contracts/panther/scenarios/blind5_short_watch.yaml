description: >-
  Nobody around, and the episode is over at 45 s: a 20 s look-around followed by the drive to
  the lab fits, a longer one does not.
horizon_s: 45
