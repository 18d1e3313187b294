# Open the door and go through (the paper's Fig. 5 and 8): the chair stops short of the
# door, somewhere (`vary`), with the arm in its pre-grasp posture (the world's start); done
# when the door has stood open (1 rad) and the chair's rear end, 55 cm behind its centre, is
# 10 cm past the doorway's plane.
skill: open_door.sct
world: door
bind: {door: door, doorway: doorway}
# what a camera sees: the handle and the frame's hinge at the arm's height (a 5 deg error
# about a floor-level site would move the perceived handle by 10 cm)
tracked: {door: handle, doorway: hinge}
timeout: 240 s
safety_force: 60 N  # manual control's threshold; shared control uses the skill's
outcomes:
  - joint: {role: door, joint: hinge, at_least: 1 rad, ever: true}
  - offset: {of: wheelchair.origin, from: doorway.origin, along: x, at_least: 65 cm}
# where a chair stops before a door varies: the door in its frame, relative to the chair
vary:
  - {objects: [door, doorway], lateral: 15 cm, depth: 15 cm, yaw: 10 deg}
