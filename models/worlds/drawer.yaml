scene: drawer
wheelchair: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
objects:
  drawer: {class: drawer, xyz: [0.95, -0.35, 0.70], rpy: [0, 0, 3.14159265]}
