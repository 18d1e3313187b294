# The door task: a door leaf on its hinge and the doorway it closes. xyz [m], rpy [rad]; they
# match models/scenes/door.xml (both origins on the hinge axis at floor level). The chair
# starts 0.3 m ahead of the scene's origin, the hinge 0.67 m ahead of it and 0.38 m to its
# right (the arm's side), centred on the 0.76 m opening.
scene: door
wheelchair: {xyz: [0.30, 0, 0], rpy: [0, 0, 0]}
objects:
  door: {class: door, xyz: [0.97, -0.38, 0]}
  doorway: {class: doorway, xyz: [0.97, -0.38, 0]}
