# A kitchen counter with a microwave-sized cupboard on it, its door hinged on the left and
# opening towards the chair; everything from the object library (models/objects/library.yaml).
# xyz [m], rpy [rad].
wheelchair: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
objects:
  # its front edge 40 cm before the chair's front (x = 0.55), its top at 90 cm
  counter: {class: counter, xyz: [0.95, -0.1, 0]}
  # on the counter, its door flush with the counter's front edge; yawed so that its x (out
  # of the door) points at the chair: the hinge at y = 0.08, the handle at y = -0.29, on the
  # arm's side
  cabinet: {class: cupboard, xyz: [0.95, 0.08, 0.9], rpy: [0, 0, 3.14159265]}
# the hand before the handle, 20 cm back (the user has turned it there)
start: {before: cabinet, back: 20 cm}
