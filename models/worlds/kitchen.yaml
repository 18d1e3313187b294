# The kitchen of the pour-water task: object instances and their poses in the world.
# xyz [m], rpy [rad]; they match models/scenes/kitchen.xml (the thermos and mug on the table).
# Edit freely; `sctc tasks` lists what can be done here.
scene: kitchen
wheelchair: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
objects:
  thermos: {class: thermos, xyz: [0.8, -0.3, 0.72], rpy: [0, 0, 1.5707963]}
  mug: {class: mug, xyz: [0.85, -0.05, 0.72], rpy: [0, 0, 1.5707963]}
