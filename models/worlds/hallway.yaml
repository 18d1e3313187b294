# A hallway: a wall with a doorway, and a door opener's push button on the wall beside it,
# 1 m above the floor. Everything is built from the object library
# (models/objects/library.yaml); xyz [m], rpy [rad].
wheelchair: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
objects:
  wall: {class: doorway, xyz: [1.02, 0.45, 0]}  # its face towards the chair at x = 0.95
  # the button's face 7.5 cm before the wall (its box on the wall); x towards the chair
  opener: {class: switch, xyz: [0.875, -0.3, 1.0], rpy: [0, 0, 3.14159265]}
# the hand raised towards the button, 20 cm before it (the user has turned it there)
start: {before: opener, back: 20 cm}
