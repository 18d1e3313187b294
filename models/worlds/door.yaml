# The door task: a door leaf on its hinge and the doorway it closes. xyz [m], rpy [rad]; they
# match models/scenes/door.xml (both origins on the hinge axis at floor level). The chair
# stops 0.15 m ahead of the scene's origin, the hinge 0.82 m ahead of it and 0.38 m to its
# right (the arm's side), centred on the 0.76 m opening: 15 cm short of where the skill
# lines it up to open the door (`doorway.stand`), its front 27 cm from the closed leaf.
scene: door
wheelchair: {xyz: [0.15, 0, 0], rpy: [0, 0, 0]}
objects:
  door: {class: door, xyz: [0.97, -0.38, 0]}
  doorway: {class: doorway, xyz: [0.97, -0.38, 0]}
# the arm in its pre-grasp posture, the hand 20 cm before the handle once the chair stands at
# `doorway.stand` (the wrist 5 deg off its stop): it rides along while the chair lines up
start: {arm: [-84 deg, -72 deg, 125 deg, -83 deg, 64 deg, -115 deg, -26 deg]}
