# The kitchen of the pour-water task: object instances and their poses in the world.
# xyz [m], rpy [rad]. Edit freely; `sctc tasks` lists what can be done here.
scene: kitchen
wheelchair: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
objects:
  thermos: {class: thermos, xyz: [0.75, -0.25, 0.75]}
  mug: {class: mug, xyz: [0.85, -0.05, 0.75]}
