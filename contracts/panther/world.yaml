# The Panther's simulated world: one floor of the NRG building as a straight corridor with named
# Nav2 waypoints off it. Coordinates in metres (x east, y north), yaw in radians (0 = east): the
# heading the robot settles to at the waypoint, like a Nav2 goal pose. The detection classes are
# what the robot's detector (YOLO on the real robot) reports. Scenarios (scenarios/*.yaml) add the
# people and things that appear, and the navigation goals that fail.
name: nrg_floor
home: nrg_entrance
corridor: {y: 0.0, x_min: -11.0, x_max: 19.0, half_width: 1.5}
waypoints:
  staircase:        {x: -10.0, y: 3.0,  yaw: 1.571}
  hallway_west:     {x: -8.0,  y: 0.0,  yaw: 3.142}
  nrg_entrance:     {x: 0.0,   y: 0.0,  yaw: 0.0}
  lab_entrance:     {x: 4.0,   y: 2.5,  yaw: 1.571}
  kitchen_entrance: {x: 8.0,   y: -2.5, yaw: -1.571}
  vending_machine:  {x: 12.0,  y: 2.5,  yaw: 1.571}
  hallway_east:     {x: 16.0,  y: 0.0,  yaw: 0.0}
  elevator:         {x: 18.0,  y: 3.0,  yaw: 1.571}
detection_classes: [person, chair, backpack]
robot:
  max_linear: 1.0        # m/s, Nav2 controller limit
  max_angular: 1.0       # rad/s
  goal_tolerance: 0.25   # m, Nav2 xy_goal_tolerance
  yaw_tolerance: 0.2     # rad, Nav2 yaw_goal_tolerance
camera:
  fov_deg: 70.0          # horizontal field of view of the detector's camera
  range_m: 8.0           # beyond this nothing is detected
  facing_tolerance: 0.25 # rad: the robot "faces" a target whose bearing is within this
# Things that are always there (any scenario adds its own).
things:
  - {id: lab_chair, class: chair, at: [4.6, 3.6]}
