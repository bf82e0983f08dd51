# A light tool (m 0.015 kg, r 0.05 m): the nodes' belief, loaded over config/tool.yaml by
# pivot_demo.launch's tool_overrides (e2e_light_tool.test gives the world the same tool).
tool:
  inertia: 0.00002
  mass: 0.015
  radius: 0.05
  tag_offset: 0.0           # the tag on the centre of mass, 0.05 m from the pivot (as the world's)
