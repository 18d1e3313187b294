# The door task: a door leaf on its hinge and the doorway it closes. xyz [m], rpy [rad].
scene: door
wheelchair: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
objects:
  door: {class: door, xyz: [1.6, -0.43, 0], rpy: [0, 0, 3.14159265]}
  doorway: {class: doorway, xyz: [1.6, -0.43, 0], rpy: [0, 0, 3.14159265]}
