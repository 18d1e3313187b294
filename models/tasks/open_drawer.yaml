# Open drawer (the paper's Fig. 6): the hand starts before the handle; done when the drawer
# has opened by 20 cm.
skill: open_drawer.sct
world: drawer
bind: {drawer: drawer}
start: {before: drawer, back: 15 cm}
tracked: {drawer: handle}  # the frame perception sees
timeout: 120 s
safety_force: 60 N  # manual control's threshold; shared control uses the skill's
outcomes:
  - joint: {role: drawer, joint: slide, at_least: 20 cm}
# the cabinet relative to the chair
vary:
  - {objects: [drawer], lateral: 10 cm, depth: 10 cm, yaw: 20 deg}
