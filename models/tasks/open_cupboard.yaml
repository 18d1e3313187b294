# Open a cupboard's (a microwave's) door towards the user: the hand starts before its bar
# handle; done when the skill has let go of the door and the door stands open by 60 deg.
skill: open_cupboard.sct
world: cupboard
bind: {cupboard: cabinet, counter: counter}
tracked: {cupboard: handle, counter: front}  # what a camera sees: the bar, the counter's edge
timeout: 90 s
safety_force: 60 N  # manual control's threshold; shared control uses the skill's
outcomes:
  - skill: success
  - joint: {role: cupboard, joint: hinge, at_least: 60 deg}
# where a chair stops before a counter varies: the counter and the cupboard on it
vary:
  - {objects: [counter, cabinet], lateral: 10 cm, depth: 10 cm, yaw: 10 deg}
