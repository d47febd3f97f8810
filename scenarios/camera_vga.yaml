# The camera into DDR: the synthetic VGA camera (59.94 fps) streams into the
# AXI VDMA, which writes each frame into one of three frame buffers through
# HP0; the firmware counts frames by the VDMA's frame interrupt and stops
# after six. frames.csv has each frame's readout end (t_end_ns) and the end
# of its last write to DDR (t_vdma_ns).
platform:
  vdma:
    enabled: true
    port: hp0
software:
  firmware: camera_frames
  dump_symbols: [camera_frames_results]
run:
  frames: 0
  sim_time: 200 ms
  trace:
    categories: [camera, frames, fw, mem]
