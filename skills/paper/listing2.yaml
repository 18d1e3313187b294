active_constraints:
  - frame: [object, tip_goal]
    mapping: [x,x,x,x,tilt_angle_limit,x]
    auxiliary_functions:
      tilt_angle_limit:
        function: stay_within_range
        reference: [object, tip_goal]
        scaling : [0,0,0,0,1,0]
        range: [-inf, 0.4]
