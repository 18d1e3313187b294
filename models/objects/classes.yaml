# The object database: classes with named frames and properties, and inheritance (`is`).
# Properties are numbers with their units (`25 cm`, `0.9 kg`); skills read them as
# `role.name` (`door.grasp_radius`), in SI units.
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
  doc: Holds liquid; has an opening. A liquid outcome counts what lies within its
    inner_radius and up to 2 cm above its height.
  frames:
    opening: {xyz: [0, 0, 0.10]}
    grasp: {xyz: [0, 0, 0.05]}
    tip: {xyz: [0, 0, 0.10]}

# Grasp frames of upright containers: z (the hand's approach) along +x of the object, the
# palm on its -x side, x (along the fingers) along -y: rpy [-pi/2, 0, -pi/2].
bottle:
  is: container
  doc: A container with a narrow opening, grasped around its body and tilted to pour.
  hold: power  # the hand closes round its body
  model: {builder: bottle}  # where a world builds one (the kitchen's thermos is its own)
  properties: {height: 25 cm, radius: 4 cm, inner_radius: 3.4 cm, mass: 0.8 kg}
  frames:
    opening: {xyz: [0, 0, 0.25]}
    tip: {xyz: [0.037, 0, 0.25]}
    grasp: {xyz: [-0.045, 0, 0.125], rpy: [-1.5707963, 0, -1.5707963]}

thermos:
  is: bottle
  doc: The pilot study's thermos, full of water (sites of models/scenes/kitchen.xml).
  properties: {height: 25 cm, radius: 4 cm, inner_radius: 3.4 cm, mass: 0.9 kg}
  frames:
    opening: {xyz: [0, 0, 0.25]}
    tip: {xyz: [0.037, 0, 0.22]}  # the spout, opposite the palm: it pours over it
    grasp: {xyz: [-0.045, 0, 0.125], rpy: [-1.5707963, 0, -1.5707963]}

mug:
  is: container
  doc: An open cup, the pouring target (sites of models/scenes/kitchen.xml).
  model: {builder: cup}
  properties: {height: 10 cm, radius: 4 cm, inner_radius: 3.5 cm, mass: 0.3 kg}
  frames:
    opening: {xyz: [0, 0, 0.10]}
    grasp: {xyz: [-0.045, 0, 0.05], rpy: [-1.5707963, 0, -1.5707963]}

handle:
  is: object
  doc: Something to pull or push by; `grasp` is oriented for the hand's approach.
  frames:
    handle: {}
    grasp: {}

drawer:
  is: handle
  doc: A drawer on a slide; origin on the floor under the closed drawer's front face, x out of
    the cabinet (the way it opens), z up. The frames move with the drawer (sites of
    models/scenes/drawer.xml); `grasp` has z into the cabinet, for a palm facing the handle.
  model: {builder: cabinet}  # the cabinet the drawer slides out of, built where a world asks
  properties: {travel: 35 cm}
  frames:
    handle: {xyz: [0.05, 0, 0.68]}
    grasp: {xyz: [0.075, 0, 0.625], rpy: [0, -1.5707963, 0]}

door:
  is: handle
  doc: A hinged door leaf that opens away from the approach side; origin on the hinge axis at
    floor level, x normal to the closed leaf pointing the way it opens, y along the leaf from
    the hinge to its free edge, z up. It turns with the leaf (sites of models/scenes/door.xml).
  model: {builder: door}
  properties:
    width: 74.4 cm
    height: 2 m
    grasp_radius: 65 cm  # from the hinge axis to the grasp frame, in the leaf's plane
  frames:
    hinge: {}  # the hinge axis, z up
    handle: {xyz: [-0.067, 0.64, 1.0]}
    grasp: {xyz: [-0.093, 0.64, 0.945], rpy: [3.1415927, -1.5707963, 0]}

doorway:
  is: object
  doc: The opening a door closes; origin on the hinge axis at floor level, x the passage
    direction, y along the opening away from the hinge, z up (the closed door's frame). It does
    not move.
  model: {builder: doorway}
  properties: {width: 76 cm}
  frames:
    passage: {xyz: [-0.02, 0.38, 0]}
    beyond: {xyz: [1.0, 0.38, 0]}
    hinge: {xyz: [0, 0, 1.0]}  # the hinge axis at handle height, z up (what perception tracks)
    # where a chair stands to open the door: centred on the opening, its front 12 cm from the
    # closed leaf, facing the passage
    stand: {xyz: [-0.67, 0.38, 0]}

wheelchair:
  doc: EDAN's power wheelchair and the person seated in it; origin at floor level in the
    chair's centre, x forward, z up. The person's frames (x forward, out of the face, z up)
    follow the seat's height and their sitting height (seat to the top of the head), in
    a 50th-percentile adult's proportions. Their head and torso are keep-out volumes,
    inflated by `keep_out`, that the safety layer enforces in every skill (sctc.sim.user);
    within `face_zone` of the head the hand moves at most at `face_speed`.
  properties:
    length: 1.1 m
    width: 65 cm
    mass: 150 kg
    # the seat's top (the `seat` geom of models/edan/edan.xml: its top at 52 cm, the
    # backrest's face at x = -28 cm); a person's back against it puts their spine about
    # 12 cm ahead of it and their head above the spine
    seat_height: 52 cm
    sitting_height: 88 cm
    head_x: -15 cm  # the head's centre, behind the chair's centre
    head_radius: 11 cm
    torso_radius: 12 cm  # the torso as a capsule along the spine, from the hip to the neck
    keep_out: 4 cm  # the margin the arm keeps from the head and the torso
    face_zone: 25 cm  # nearer the head than this, the hand's speed is bounded
    face_speed: 5 cm/s
  frames:
    origin: {}
    seat: {xyz: [0, 0, seat_height]}
    user: {xyz: [0, 0, 0.9]}
    head: {xyz: [head_x, 0, seat_height + sitting_height - 12 cm]}
    eyes: {xyz: [head_x + 8 cm, 0, seat_height + 0.87 * sitting_height]}
    mouth: {xyz: [head_x + 9 cm, 0, seat_height + 0.75 * sitting_height]}
    chin: {xyz: [head_x + 7 cm, 0, seat_height + 0.71 * sitting_height]}
    chest: {xyz: [head_x + 11 cm, 0, seat_height + 0.45 * sitting_height]}
    lap: {xyz: [head_x + 25 cm, 0, seat_height + 15 cm]}

ee:
  doc: The robot's end-effector; tcp at the palm centre, z out of the palm.
  frames:
    tcp: {}
    flange: {xyz: [-0.075, 0, -0.015], rpy: [3.1415927, -1.5707963, 0]}  # ee.flange site

world:
  doc: The world frame, z up.
  frames:
    origin: {}
