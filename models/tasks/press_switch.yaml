# Press a door opener's push button beside a doorway: done when the button has been pushed
# in by 5 mm (its travel is 8 mm) and the hand has come back 6 cm off it.
skill: press_switch.sct
world: hallway
bind: {switch: opener}
tracked: {switch: press}  # what a camera sees: the button's face
timeout: 60 s
safety_force: 40 N
outcomes:
  - skill: success
  - joint: {role: switch, joint: press, at_least: 5 mm, ever: true}
# where a chair stops before the wall varies: the wall and the button, relative to the chair
vary:
  - {objects: [wall, opener], lateral: 15 cm, depth: 10 cm, yaw: 10 deg}
