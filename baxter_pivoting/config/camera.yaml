# tag_angle's settings: private parameters of the node `tag_angle` (launch/tag_angle.launch).
# The camera itself comes from camera/image_raw + camera/camera_info (remap for a real camera);
# its pose from tf (the image's frame_id -> pivot_frame at the image stamp).
tag:
  family: tag36h11          # libapriltag family of the tag on the tool
  id: 0                     # only this id is measured; other tags are ignored
  edge_size: 0.03           # m, edge of the black square (libapriltag's tag size)
detector:
  decimation: 2.0           # libapriltag quad_decimate: >1 is faster; the corners are refined at full
                            # resolution, so accuracy holds, but small tags are lost: 2 needs the black
                            # square >= ~30 px (the sim's is 46), use 1 below that (bench_tag_angle)
  threads: 1                # libapriltag worker threads
  sharpening: 0.25          # libapriltag decode_sharpening
  blur: 0.8                 # px, libapriltag quad_sigma for quad finding: with sensor noise it is both
                            # faster (no noise fragments) and more accurate (bench_tag_angle); 0 = none
  max_hamming: 0            # corrected bits accepted; 0 so a partly covered tag is never decoded
  min_decision_margin: 20.0 # below this decision margin a decode is doubted (blur, cover)
  edge_margin: 2.0          # px the whole tag, white border included, must keep from the image edge
  max_reprojection_error: 0.5  # px rms of the corners for the best pose; more = not a flat square
geometry:
  mounting_offset: 0.0      # rad, the tag's x axis from the tool's direction, about the pivot axis
  reference_direction: [1.0, 0.0]  # (x, y) in the pivot frame where theta = 0 (design: pivot x)
  max_tilt: 0.35            # rad, largest angle between the tag normal and the pivot axis accepted
  ambiguity_tilt_margin: 0.02  # rad: pose hypotheses this close in tilt are resolved by continuity
grasp:                      # r from the tag's place on the tool (tag/grasp_offset.h): the uncertainty's terms
  calibration_sigma: 0.001  # m, the camera's position error in the pivot frame (a hand-eye calibration's)
  depth_sigma: 0.005        # m, the error of the tag pose's depth from the camera (a 30 mm tag at 0.35 m
                            # spans ~45 px: its depth is the pose's weakest coordinate)
  min_tag_distance: 0.02    # m: a tag centre closer to the pivot axis along the tool overlaps the fingers
                            # (pads ~ 10 mm, the tag's half-diagonal 21 mm): no measurement of the grasp
stillness:
  threshold: 0.01           # rad, max - min of the angle over the window for "stationary" (the sim
                            # camera's noise alone spreads still angles by up to ~0.003 rad)
  window: 0.25              # s; the window is the longer of this and min_samples frames. The executor
                            # waits it out after every pivot (the tool must be watched still): 0.25 s
                            # is 8 frames of the 30 Hz sim camera (it was 0.5 s, half an observation
                            # of 0.45 s); a 15 Hz camera makes it 5 frames, 0.27 s
  min_samples: 5            # frames the window must hold
  jump_threshold: 0.3       # rad from a still tool's angle beyond which one frame is doubted
  place_jump: 0.01          # m: a tag place this far from the window's median restarts the window (the tool
                            # moved in the fingers while its angle stayed: a regrasp); the places' noise is
                            # ~1.7 mm sd per frame on the sim camera (its depth error)
pivot_frame: pivot          # the angle's frame (z = pivot axis)
tool_frame: tool            # the measured tool frame broadcast as a child of pivot_frame
tag_frame: tool_tag         # the measured tag broadcast as a child of the camera's frame
transform_timeout: 0.05     # s to wait for the camera -> pivot transform at an image's stamp
measure_timeout: 5.0        # s, measure_angle's wait when the request says 0
camera_info_timeout: 2.0    # s without camera_info before it is reported missing
max_image_pixels: 2400000   # width x height above this is refused unprocessed (1920x1200 fits): one
                            # 4000x3000 frame would leave tens of MB in the detector's buffers
