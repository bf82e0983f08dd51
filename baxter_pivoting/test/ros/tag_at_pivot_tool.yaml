# The tag fixed over the pivot point (0.084 m towards the pivot from the centre of mass): the nodes'
# belief, loaded over config/tool.yaml by pivot_demo.launch's tool_overrides (e2e_grasp_tag_at_pivot.test
# puts the world's tag there too). Its place says nothing of the grasp.
tool:
  tag_offset: -0.084
