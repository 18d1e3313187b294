scene: door
wheelchair: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
objects:
  door: {class: door, xyz: [1.3, -0.43, 0], rpy: [0, 0, 1.5707963]}
