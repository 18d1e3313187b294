# The object database: classes with named frames and properties, and inheritance (`is`).
# Frames are offsets from the object's origin: xyz [m], rpy [rad] (R = Rz(yaw) Ry(pitch) Rx(roll)).
# A frame with `facing` is derived at run time: origin at `body`, z up (along the world's z),
# x the horizontal direction towards `toward` ([role, frame]; `goal` is the skill's target).
# A skill written for a class applies to every subclass (a skill for `bottle` runs on a thermos).

object:
  doc: Anything the robot can perceive.
  frames:
    origin: {}
    grasp: {}
    tip: {}
    tip_goal: {facing: {body: tip, toward: [goal, opening]}}

container:
  is: object
  doc: Holds liquid; has an opening.
  properties: {volume_l: 0.3}
  frames:
    opening: {xyz: [0, 0, 0.10]}
    grasp: {xyz: [0, 0, 0.05]}
    tip: {xyz: [0, 0, 0.10]}

bottle:
  is: container
  doc: A container with a narrow opening, grasped around its body and tilted to pour.
  properties: {height_m: 0.25, radius_m: 0.04, mass_kg: 0.8}
  frames:
    opening: {xyz: [0, 0, 0.25]}
    tip: {xyz: [0, 0, 0.25]}
    grasp: {xyz: [0, 0, 0.12]}

thermos:
  is: bottle
  doc: The pilot study's thermos, full of water.
  properties: {height_m: 0.26, radius_m: 0.04, mass_kg: 1.0}
  frames:
    opening: {xyz: [0, 0, 0.26]}
    tip: {xyz: [0, 0, 0.26]}
    grasp: {xyz: [0, 0, 0.13]}

mug:
  is: container
  doc: An open cup, the pouring target.
  properties: {height_m: 0.10, radius_m: 0.045, mass_kg: 0.3}
  frames:
    opening: {xyz: [0, 0, 0.10]}
    grasp: {xyz: [0, 0, 0.05]}

handle:
  is: object
  doc: Something to pull or push by; `grasp` is oriented for the hand's approach.
  frames:
    handle: {}
    grasp: {}

drawer:
  is: handle
  doc: A drawer on a slide; its origin is at the front face, x pointing out of the cabinet.
  properties: {travel_m: 0.35}
  frames:
    handle: {xyz: [0.03, 0, 0]}
    grasp: {xyz: [0.03, 0, 0]}

door:
  is: handle
  doc: A hinged door leaf; origin on the hinge axis at floor level, x across the leaf, y out of the
    leaf towards the side it opens from, z up. It turns with the leaf.
  properties: {width_m: 0.86, height_m: 2.0}
  frames:
    hinge: {}
    handle: {xyz: [0.78, 0.06, 1.0]}
    grasp: {xyz: [0.78, 0.06, 1.0]}

doorway:
  is: object
  doc: The opening a door closes; origin on the hinge side at floor level, x across the opening,
    y towards the approach side, z up. It does not move.
  properties: {width_m: 0.86}
  frames:
    passage: {xyz: [0.43, 0, 0]}
    beyond: {xyz: [0.43, -1.0, 0]}

wheelchair:
  doc: EDAN's power wheelchair; origin at floor level in the chair's centre, x forward, z up.
  properties: {length_m: 1.1, width_m: 0.65, mass_kg: 150}
  frames:
    origin: {}
    seat: {xyz: [0, 0, 0.5]}
    user: {xyz: [0, 0, 0.9]}

ee:
  doc: The robot's end-effector; tcp at the palm centre, z out of the palm.
  frames:
    tcp: {}
    flange: {xyz: [0, 0, -0.10]}

world:
  doc: The world frame, z up.
  frames:
    origin: {}
