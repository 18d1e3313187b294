# The door task: a door leaf on its hinge and the doorway it closes. xyz [m], rpy [rad]; they
# match models/scenes/door.xml (both origins on the hinge axis at floor level).
scene: door
wheelchair: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
objects:
  door: {class: door, xyz: [0.97, 0.38, 0]}
  doorway: {class: doorway, xyz: [0.97, 0.38, 0]}
