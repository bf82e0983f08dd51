# rviz markers of the pivot: node `pivot_markers` and its rostest.
pivot_add_node(pivot_markers
  src/nodes/pivot_markers/pivot_markers_node.cpp
  src/nodes/pivot_markers/pivot_markers_ros.cpp)

if(CATKIN_ENABLE_TESTING)
  # The node against scripted angles, plans and estimates (no other node).
  add_rostest(test/ros/pivot_markers.test DEPENDENCIES ${PROJECT_NAME}_pivot_markers)
endif()
