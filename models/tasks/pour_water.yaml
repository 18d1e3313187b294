# Pour water (the paper's Fig. 1 and Table I): the thermos starts in the hand, grasped
# through contact; done when 80 % of its liquid is in the mug and none is in flight.
skill: pour_water.sct
world: kitchen
bind: {grasped: thermos, target: mug}
start: {in_hand: grasped}
timeout: 180 s  # the paper's manual users took 95 s on average: a cap no condition meets early
safety_force: 25 N  # manual control's threshold; shared control uses the skill's
outcomes:
  - liquid: {from: grasped, into: target, at_least: 0.8}
# the thermos and the mug anywhere near their places on the table, within the arm's reach
vary:
  - {objects: [thermos], lateral: 5 cm, depth: 5 cm, yaw: 30 deg}
  - {objects: [mug], lateral: 10 cm, depth: 5 cm, yaw: 30 deg}
