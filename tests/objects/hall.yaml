# A test world built from the object library only (tests/objects/test_built_worlds.py).
objects:
  # beyond the arm's reach: nothing controls it here, and it sags under gravity
  table1: {class: table, xyz: [1.3, 0, 0], params: {length: 60 cm}}
  tall: {class: cup, xyz: [1.2, -0.1, 0.72], params: {height: 14 cm}}
  short: {class: cup, xyz: [1.2, 0.1, 0.72]}
  cabinet: {class: cupboard, xyz: [0.9, 0.9, 0.5], rpy: [0, 0, 3.14159265]}
