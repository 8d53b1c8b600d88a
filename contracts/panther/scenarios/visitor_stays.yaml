description: A person walks up ahead of the robot after 4 s and stays for a minute.
horizon_s: 120
people:
  - {id: visitor, at: [5.0, 1.5], appear: {at: 4.0}, leave: {after: 60.0}}
