# Short waits so that the executor's rostest sees each abort quickly.
timeouts:
  robot_state: 1.0
  plan: 2.0
  measure: 1.0
  reset: 5.0
  gripper: 2.0
