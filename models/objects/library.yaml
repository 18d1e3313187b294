# The library of objects with physical models: each class's `model` names a parametric
# builder (sctc/objects/models; `sctc objects --builders` lists them and their
# parameters), whose parameters are the class's properties of the same name. A world
# builds any of these anywhere, with its own sizes (`params: {height: 12 cm}`).
# Frames may be written in terms of the properties (`[0, 0, height]`), so they follow the
# object's size. Grasp frames of upright containers: z (the hand's approach) along +x of
# the object, the palm on its -x side, x (along the fingers) along -y.

cup:
  is: container
  doc: A cup or mug with a handle on +y; origin at the centre of its base, z up.
  model: {builder: cup}
  properties: {height: 10 cm, radius: 4 cm, inner_radius: 3.5 cm, mass: 0.3 kg, handle: 1}
  frames:
    opening: {xyz: [0, 0, height]}
    tip: {xyz: [radius, 0, height]}  # the rim opposite the palm: it pours over it
    grasp: {xyz: [-radius - 5 mm, 0, height / 2], rpy: [-90 deg, 0, -90 deg]}
    handle_grip: {xyz: [0, radius + 1.5 cm, height / 2]}  # the handle's middle

bowl:
  is: container
  doc: A wide, low bowl; origin at the centre of its base, z up.
  model: {builder: bowl}
  properties: {height: 7 cm, inner_radius: 5 cm, mass: 0.35 kg}
  frames:
    opening: {xyz: [0, 0, height]}
    tip: {xyz: [inner_radius, 0, height]}
    grasp: {xyz: [-inner_radius - 2 cm, 0, height / 2], rpy: [-90 deg, 0, -90 deg]}

plate:
  is: object
  doc: A dinner plate; origin at the centre of its underside, z up.
  model: {builder: plate}
  properties: {radius: 13 cm, mass: 0.5 kg}
  frames:
    top: {xyz: [0, 0, 5 mm]}
    grasp: {xyz: [-radius, 0, 1 cm], rpy: [-90 deg, 0, -90 deg]}

spoon:
  is: object
  doc: A spoon lying on its back, the bowl towards +x; origin at the handle's end.
  model: {builder: spoon}
  properties: {handle_length: 13 cm, mass: 0.04 kg}
  frames:
    grasp: {xyz: [handle_length / 2, 0, 1 cm], rpy: [180 deg, 0, 0]}
    tip: {xyz: [handle_length + 3 cm, 0, 1 cm]}

box:
  is: object
  doc: A rigid box (a package); origin at the centre of its bottom face, z up.
  model: {builder: box}
  properties: {size_x: 10 cm, size_y: 7 cm, size_z: 5 cm, mass: 0.2 kg}
  frames:
    top: {xyz: [0, 0, size_z]}
    grasp: {xyz: [-size_x / 2 - 5 mm, 0, size_z / 2], rpy: [-90 deg, 0, -90 deg]}

sponge:
  is: object
  doc: A kitchen sponge, light and soft; origin at the centre of its bottom face, z up.
  model: {builder: sponge}
  properties: {size_x: 9 cm, size_y: 6 cm, size_z: 3 cm, mass: 0.02 kg}
  frames:
    top: {xyz: [0, 0, size_z]}
    grasp: {xyz: [0, 0, size_z + 1 cm], rpy: [180 deg, 0, 90 deg]}  # from above

surface:
  is: object
  doc: Something to put things on; `top` is the centre of its top surface.
  frames:
    top: {}

table:
  is: surface
  doc: A table on four legs; origin on the floor under the top's centre, z up.
  model: {builder: table}
  properties: {length: 1.2 m, width: 70 cm, height: 72 cm}
  frames:
    top: {xyz: [0, 0, height]}

counter:
  is: surface
  doc: A kitchen counter, a solid block; origin on the floor under its front edge's
    centre, x into the counter, z up.
  model: {builder: counter}
  properties: {depth: 60 cm, width: 1.2 m, height: 90 cm}
  frames:
    top: {xyz: [depth / 2, 0, height]}
    front: {xyz: [0, 0, height]}  # the front edge's centre

shelf:
  is: object
  doc: A bookcase of boards; origin on the floor at the centre of its front, x into it.
  model: {builder: shelf}
  properties: {width: 80 cm, depth: 30 cm, height: 1.8 m, boards: 5}
  frames:
    front: {}

cupboard:
  is: handle
  doc: A cupboard or microwave whose hinged front door opens towards the user (pull).
    Origin on the hinge axis at the door's bottom, x out of the front (towards the user), y
    along the closed door from the hinge to its free edge, z up. The frames turn with the
    door; `grasp` has z into the door, for a palm facing its vertical bar handle. The hinge's
    friction holds the door where it is let go (a microwave's door stays open).
  model: {builder: cupboard}
  properties:
    width: 40 cm
    height: 35 cm
    hinge_side: -1  # the hinge on the left, seen from the front (the frames assume it)
    handle_offset: 3.5 cm  # the bar's axis in front of the door
    handle_inset: 3 cm  # the bar's axis in from the free edge
    # hinge friction above the closer's 0.25 N*m at 60 deg: an open door stays open
    frictionloss: 0.35
    # from the hinge axis to the grasp frame, horizontally: the tcp 6 cm in front of the
    # door's plane and 42.5 cm along it (sqrt(6^2 + 42.5^2) cm)
    grasp_radius: 42.9 cm
  frames:
    hinge: {}
    handle: {xyz: [handle_offset, width - handle_inset, height / 2]}
    # the palm 2.5 cm in front of the bar, the fingers (x) towards the hinge, the bar 5.5 cm
    # along them, where the hook curls round it (as the drawer's grasp sits under its bar)
    grasp: {xyz: [handle_offset + 2.5 cm, width - handle_inset + 5.5 cm, height / 2], rpy: [90 deg, 0, -90 deg]}

switch:
  is: object
  doc: A push button on a wall plate, such as a door opener's; origin at the centre of the
    button's face at rest, x out of the wall (towards the user), z up. `press` is the palm
    on the face (z into the wall, the fingers up); `pressed` is the palm with the button
    pushed in fully. Its spring pushes back with 2 N at rest and 5.2 N at the end stop.
  model: {builder: switch}
  properties:
    button_size: 12 cm  # a push plate as wide as the palm: whatever touches it presses it
    plate_size: 13 cm
    plate_thickness: 6 cm  # a surface-mounted box: the hand's thumb and wrist clear the wall
    button_depth: 2 cm
    protrusion: 1.5 cm
    travel: 8 mm
    stiffness: 400 N/m
  frames:
    face: {part: button}
    press: {rpy: [0, -90 deg, 0], part: body}
    grasp: {rpy: [0, -90 deg, 0], part: body}  # where a start "before" the switch aims
    pressed: {xyz: [-travel + 2 mm, 0, 0], rpy: [0, -90 deg, 0], part: body}
