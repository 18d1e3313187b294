input_mapping:
  - frame: [wheelchair, origin]
    mapping: [0,0,x_3,0,0,0]
    scaling: [0,0,1,0,0,0]
  - frame: [bottle, tip_goal]
    mapping: [0,0,0,0,bottle_rotation,0]
    auxiliary_functions:
      bottle_rotation:
        function: normalized_scalar
        target_frame: [bottle, tip, X]
        mapping: [x_1,x_2,0,0,0,0]
        scaling: [2,2,0,0,0,0]
