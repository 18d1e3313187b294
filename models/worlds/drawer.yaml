# The drawer task: a cabinet whose top drawer opens towards EDAN. xyz [m], rpy [rad]; they
# match models/scenes/drawer.xml.
scene: drawer
wheelchair: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
objects:
  drawer: {class: drawer, xyz: [0.8, -0.3, 0], rpy: [0, 0, 3.14159265]}
