# scenario 'cpu_timer_irq' as run: every key, defaults filled in
platform:  # processor, bus and memory
  cpu:  # the Cortex-A9 instruction-set simulator (used when software.firmware is set)
    clock: 666.666687 MHz  # CPU clock
    cpi: 1  # cycles per instruction: simulated time = instructions x cpi / clock
    quantum_instructions: 10000  # instructions the ISS runs ahead of SystemC time before it synchronises
    memory_model: "dmi"  # dmi: the CPU reads and writes DDR directly (no bus traffic, fastest); cache: a cache model whose line fills and write-backs go over the bus
    cache:  # the cache model (memory_model: cache)
      size: 512 KiB  # capacity (a power of two)
      ways: 8  # associativity (a power of two)
      line: 32 B  # line size (a power of two; one burst on the CPU's port)
    gdb_port: 0  # 0: no debugger; otherwise the run starts halted and waits for gdb (target remote :PORT) on 127.0.0.1:PORT
  bus:  # the AXI interconnect in front of the DDR
    clock: 355.555555 MHz  # switch clock: at most one burst forwarded per clock and DDR port channel
    arbitration: "round_robin"  # per DDR port and channel: round_robin; fixed_priority (ports.N.priority); qos (higher AxQOS first, round robin within a level)
    max_burst_beats: 16  # longest burst forwarded (AXI3: 16); longer ones, and any crossing 4 KiB, are split
    ports:  # AXI ports where masters attach, one master each
      - name: "hp0"  # port name, used by traffic.N.port
        clock: 150 MHz  # clock of the port's AXI channels
        width_bits: 64  # data width of the port
        ddr_port: "hp01"  # the DDR controller port (platform.ddr.ports.N.name) it feeds
        read_outstanding: 8  # reads in flight the port accepts
        write_outstanding: 8  # writes in flight the port accepts
        request_latency_cycles: 1  # port clocks from the end of the address beat (write: the last data beat) to the switch
        response_latency_cycles: 1  # port clocks from the memory's response to the port's response channel
        priority: 0  # fixed_priority arbitration: higher goes first
      - name: "hp1"  # port name, used by traffic.N.port
        clock: 150 MHz  # clock of the port's AXI channels
        width_bits: 64  # data width of the port
        ddr_port: "hp01"  # the DDR controller port (platform.ddr.ports.N.name) it feeds
        read_outstanding: 8  # reads in flight the port accepts
        write_outstanding: 8  # writes in flight the port accepts
        request_latency_cycles: 1  # port clocks from the end of the address beat (write: the last data beat) to the switch
        response_latency_cycles: 1  # port clocks from the memory's response to the port's response channel
        priority: 0  # fixed_priority arbitration: higher goes first
      - name: "hp2"  # port name, used by traffic.N.port
        clock: 150 MHz  # clock of the port's AXI channels
        width_bits: 64  # data width of the port
        ddr_port: "hp23"  # the DDR controller port (platform.ddr.ports.N.name) it feeds
        read_outstanding: 8  # reads in flight the port accepts
        write_outstanding: 8  # writes in flight the port accepts
        request_latency_cycles: 1  # port clocks from the end of the address beat (write: the last data beat) to the switch
        response_latency_cycles: 1  # port clocks from the memory's response to the port's response channel
        priority: 0  # fixed_priority arbitration: higher goes first
      - name: "hp3"  # port name, used by traffic.N.port
        clock: 150 MHz  # clock of the port's AXI channels
        width_bits: 64  # data width of the port
        ddr_port: "hp23"  # the DDR controller port (platform.ddr.ports.N.name) it feeds
        read_outstanding: 8  # reads in flight the port accepts
        write_outstanding: 8  # writes in flight the port accepts
        request_latency_cycles: 1  # port clocks from the end of the address beat (write: the last data beat) to the switch
        response_latency_cycles: 1  # port clocks from the memory's response to the port's response channel
        priority: 0  # fixed_priority arbitration: higher goes first
      - name: "gp0"  # port name, used by traffic.N.port
        clock: 100 MHz  # clock of the port's AXI channels
        width_bits: 32  # data width of the port
        ddr_port: "other"  # the DDR controller port (platform.ddr.ports.N.name) it feeds
        read_outstanding: 8  # reads in flight the port accepts
        write_outstanding: 8  # writes in flight the port accepts
        request_latency_cycles: 1  # port clocks from the end of the address beat (write: the last data beat) to the switch
        response_latency_cycles: 1  # port clocks from the memory's response to the port's response channel
        priority: 0  # fixed_priority arbitration: higher goes first
      - name: "cpu"  # port name, used by traffic.N.port
        clock: 333.333333 MHz  # clock of the port's AXI channels
        width_bits: 64  # data width of the port
        ddr_port: "cpu"  # the DDR controller port (platform.ddr.ports.N.name) it feeds
        read_outstanding: 8  # reads in flight the port accepts
        write_outstanding: 8  # writes in flight the port accepts
        request_latency_cycles: 1  # port clocks from the end of the address beat (write: the last data beat) to the switch
        response_latency_cycles: 1  # port clocks from the memory's response to the port's response channel
        priority: 0  # fixed_priority arbitration: higher goes first
  ddr:  # external DDR memory
    model: "ddr3"  # timing model: ddr3 = banks, rows, refresh and a scheduler; fixed_latency = fixed access latency plus a shared data bus
    base: 0x00000000  # physical base address of the DDR
    size: 512 MiB  # DDR capacity
    clock: 533.333333 MHz  # DDR clock (tCK = 1 / clock)
    width_bits: 32  # data bus width of the DDR interface
    transfers_per_clock: 2  # data transfers per clock (2 for DDR)
    read_latency_cycles: 14  # fixed_latency: clocks from accepting a read to its first data beat
    write_latency_cycles: 13  # fixed_latency: clocks from accepting a write to its first data beat
    timing:  # ddr3: device timing in DDR clocks (JEDEC JESD79-3 names)
      cl: 7  # CAS latency: RD to first read data, clocks
      cwl: 6  # CAS write latency: WR to first write data, clocks
      t_rcd: 7  # ACT to RD/WR, clocks
      t_rp: 7  # PRE to ACT, clocks
      t_ras: 20  # ACT to PRE, clocks
      t_wr: 8  # end of write data to PRE (write recovery), clocks
      t_wtr: 4  # end of write data to RD, clocks
      t_rtp: 4  # RD to PRE, clocks
      t_ccd: 4  # column command to column command, clocks
      t_rrd: 6  # ACT to ACT in different banks, clocks
      t_faw: 27  # window holding at most four ACTs, clocks
      t_rfc: 86  # REF to the next command, clocks
      t_refi: 4160  # average interval between REF commands, clocks
      burst_length: 8  # BL: data transfers per column command
      banks: 8  # banks per rank
      columns: 1024  # columns per row (row = columns x bus width bytes)
    ports:  # ddr3: controller ports, each with its own queue
      - name: "cpu"  # port name, used by platform.bus.ports.N.ddr_port
        queue_depth: 8  # requests the port queue holds
        priority: 0  # fixed_priority port arbitration: higher goes first
      - name: "hp01"  # port name, used by platform.bus.ports.N.ddr_port
        queue_depth: 8  # requests the port queue holds
        priority: 0  # fixed_priority port arbitration: higher goes first
      - name: "hp23"  # port name, used by platform.bus.ports.N.ddr_port
        queue_depth: 8  # requests the port queue holds
        priority: 0  # fixed_priority port arbitration: higher goes first
      - name: "other"  # port name, used by platform.bus.ports.N.ddr_port
        queue_depth: 8  # requests the port queue holds
        priority: 0  # fixed_priority port arbitration: higher goes first
    port_arbitration: "round_robin"  # ddr3: how port queues take turns to enter the request queue
    scheduler: "fr_fcfs"  # ddr3: fr_fcfs = each clock, the oldest row hit whose column command can issue, else the oldest request whose bank can take its next command (banks work in parallel); fr_fcfs_in_order = oldest row hit, else oldest, one request at a time (the scheduler before bank parallelism); fcfs = oldest, one at a time
    qos_first: true  # ddr3: requests with a higher AxQOS are scheduled first (the policy orders each level)
    queue_depth: 16  # ddr3: request queue entries (a request holds one until its last column command)
    preload: []  # files copied into DDR before the run starts
  fpga:  # the programmable logic the IPs must fit (vp/fpga/fpga.h)
    device: "xc7z020"  # the Zynq-7000 device whose programmable logic holds the IPs (DS190's LUTs, FFs, BRAMs, DSPs): the enabled IPs' estimates must fit it
    allow_overfit: false  # IPs that do not fit the device are a warning instead of an error
  vdma:  # the AXI VDMA write channel: camera frames into DDR
    enabled: false  # put the VDMA in the platform, fed by the camera
    port: "hp0"  # the bus port (platform.bus.ports.N.name) its AXI master drives
    line_buffer: 4 KiB  # stream FIFO in front of the AXI master; a line that does not fit is dropped
    max_burst_beats: 16  # longest write burst, in data beats
    outstanding: 8  # writes in flight at most
    stop_on_geometry_error: true  # a frame not of the programmed HSIZE x VSIZE (SOF/EOL early or late) ends the run naming both sizes; false: VDMASR's error bits and ErrIrq only
  depth_vdma:  # a second AXI VDMA write channel: the RGB-D camera's depth stream (16-bit) into DDR
    enabled: false  # put the VDMA in the platform, fed by the camera
    port: "hp1"  # the bus port (platform.bus.ports.N.name) its AXI master drives
    line_buffer: 4 KiB  # stream FIFO in front of the AXI master; a line that does not fit is dropped
    max_burst_beats: 16  # longest write burst, in data beats
    outstanding: 8  # writes in flight at most
    stop_on_geometry_error: true  # a frame not of the programmed HSIZE x VSIZE (SOF/EOL early or late) ends the run naming both sizes; false: VDMASR's error bits and ErrIrq only
  dma:  # the AXI DMA: memory to stream and stream to memory
    enabled: false  # put the AXI DMA in the platform
    port: "hp2"  # the bus port (platform.bus.ports.N.name) its AXI master drives
    clock: 100 MHz  # the DMA's clock: stream beats and the delay timer
    stream_bytes: 4  # AXI4-Stream data width, bytes per clock
    max_burst_beats: 16  # longest burst, in data beats
    outstanding: 4  # transactions in flight at most
    loopback_fifo: 4 KiB  # the FIFO from the MM2S stream to the S2MM stream
    scatter_gather: true  # descriptor chains (C_INCLUDE_SG); false: simple mode (address and length)
ips:  # the vision IPs in the programmable logic
  fast_brief:  # the FAST + BRIEF extractor IP (seed 001)
    enabled: false  # put the FAST + BRIEF IP in the platform (camera stream in, records into the AXI DMA's S2MM channel)
    threshold: 20  # FAST threshold t (THRESHOLD's reset value)
    nms: true  # 3 x 3 non-maximum suppression (CONTROL.NMS's reset value)
    max_features: 1000  # features sent per frame at most; later ones are dropped (MAX_FEATURES's reset value)
    pipeline_latency: 12  # pixel clocks from a feature's last window pixel to its record in the FIFO
    fifo: 2 KiB  # the output FIFO in front of the stream
  correlator:  # the N-core BRIEF correlator IP (seed 001)
    enabled: false  # put the BRIEF correlator IP in the platform (camera stream in)
    n: 20  # correlator cores (the paper's 20)
    popcount: "lut6"  # 128-bit popcount: adder_tree (7 stages, 150.921 MHz), lut6 (5 stages, 160.436 MHz), bram (3 stages, 140 MHz)
    scheduler: false  # let a core serve several windows that share no row (more slots than cores)
    allow_overclock: false  # a pixel clock above the popcount's fmax is a warning instead of an error
  hoofr_extract:  # the HOOFR extractor IP (seed 000)
    enabled: false  # put the HOOFR extractor IP in the platform (camera stream in, records into the AXI DMA's S2MM channel)
    threshold: 7  # FAST threshold t (THRESHOLD's reset value)
    cells_x: 24  # cell columns of the bucketing grid
    cells_y: 14  # cell rows of the bucketing grid
    border: 31  # pixels left out on every side (the descriptor's boxes reach 30 out, the integral one more)
    per_cell: 10  # corners a cell keeps, the first in raster order (its keypoint buffer slots)
    top_k: 10  # keypoints a cell keeps, the highest Hessian responses (TOP_K's reset value)
    max_keypoints: 3360  # keypoints sent per frame at most; later ones are dropped (MAX_KEYPOINTS's reset value)
    pipeline_latency: 17  # pixel clocks from a cell row's last decision to its records in the buffer
    record_buffer: 24 KiB  # the keypoint record buffer in front of the stream (the output FIFO)
  hoofr_match:  # the HOOFR matcher IP (seed 000)
    enabled: false  # put the HOOFR matcher IP in the platform (its AXI master reads keypoint tables and writes results)
    port: "hp3"  # the bus port (platform.bus.ports.N.name) its AXI master drives
    clock: 150 MHz  # the matcher's clock: lanes and AXI master
    lanes: 4  # matching lanes, each a share of the queries and one 256-bit XOR + popcount per clock
    staging: 64 KiB  # on-chip buffer of a pass's descriptors (queries and their candidate cell rows)
    max_burst_beats: 16  # longest burst, in data beats
    outstanding: 8  # transactions in flight at most
    query_setup_cycles: 1  # clocks a lane spends per query before its first comparison
    pipeline_depth: 4  # clocks from a lane's last comparison to its result (XOR, popcount, compare)
camera:  # the camera's video timing
  enabled: true  # false: no camera at all (a CPU or bus scenario): no image is rendered or read, no frame streams, no ground truth is written
  timing: "vga"  # where h_total, v_total and pclk_hz come from when not given: a VESA/CEA-861 preset (which also fixes width and height), cvt_rb (CVT reduced blanking for width x height at fps, or 60 Hz), custom (the keys' own defaults), or auto (the preset of that size if there is one, else cvt_rb; all three given: custom)
  width: 640  # active pixels per line
  height: 480  # active lines per frame
  h_total: 800  # pixel clocks per line, active + horizontal blanking
  v_total: 525  # lines per frame, active + vertical blanking
  pclk_hz: 25.175 MHz  # pixel clock, with its unit (25.175 MHz)
  fps: 0  # frame rate; 0 = free-running at pclk_hz / (h_total * v_total); otherwise extra vertical blanking stretches each frame to round(pclk_hz / fps) clocks
  start: 0 s  # time of the first pixel of frame 0
  mode: "line"  # line: a stream transaction per active line, carrying each pixel's time; pixel: one per pixel clock (slow; proves line mode exact)
  format: "grey8"  # pixel format: 8-bit grey
  delivery: "sensor"  # sensor: the camera streams each frame live at pclk_hz, at fps; memory: the frames are put in DDR before the run (the frame store) and the VDMA's read channel streams each frame the firmware sends, at pclk_hz (the PL clock), in h_total x v_total clocks; fps is then the recording's rate (its timestamps)
  source:  # where the images come from
    kind: "synthetic"  # synthetic: a rendered 3-D room with exact ground truth; folder: images in name order; tum, euroc, kitti: those data sets' layouts, with their ground truth
    path: ~  # the folder or data-set root (relative to the scenario file)
    size_policy: "error"  # an image whose size is not the camera's: error, resize (area), or crop (centred)
    scene: "room"  # synthetic: a textured room; room_box adds a textured box on the floor
    trajectory: "circle"  # synthetic: circle (looking outwards), line (back and forth), shake (hand-held jitter around a point), rotation (turning on the spot)
    fov_deg: 60  # synthetic: horizontal field of view
    speed_mps: 0.5  # synthetic: speed along the trajectory
    noise_sigma: 0  # synthetic: Gaussian noise, grey levels (seeded)
    blur_sigma: 0  # synthetic: Gaussian blur, pixels
    intrinsics:  # the pinhole camera of the images as the camera streams them (all four, in pixels), for a data set that does not give it; unset: the source's own
      fx: 0  # focal length, x, pixels
      fy: 0  # focal length, y, pixels
      cx: 0  # principal point, x, pixels
      cy: 0  # principal point, y, pixels
traffic: []  # traffic generators: AXI masters that load the bus
software:  # what the CPU runs
  firmware: "timer_irq"  # the firmware the CPU runs: an app name (hello) or a path to an ELF; unset: no CPU
  dump_symbols: []  # firmware symbols (data objects) whose memory is written to symbols/NAME.bin when the run ends, as the CPU sees it
  mapping:  # where each vision stage runs: hw (its IP) or sw (the CPU)
    extract: "hw"  # feature extraction: hw (the FAST + BRIEF IP) or sw (the same algorithm on the CPU, over the frame the VDMA wrote)
    correlate: "hw"  # descriptor search in windows: hw (the correlator IP) or sw (the CPU, over the frame the VDMA wrote)
    hoofr_extract: "hw"  # HOOFR keypoints: hw (the HOOFR extractor IP) or sw (the same algorithm on the CPU, over the frame the VDMA wrote)
    hoofr_match: "hw"  # HOOFR matching against the previous frame: hw (the HOOFR matcher IP) or sw (the same on the CPU)
  track:  # the feature tracker (the track app)
    max_tracks: 20  # tracks kept at most
    drop_late_frames: true  # behind the camera, take the newest complete frame and count the skipped; false: every frame in order (the VDMA ring must be deep enough)
    window: 12  # search window half-size in pixels (grows with each miss)
    max_distance: 20  # a match's Hamming distance at most (of 128)
    max_misses: 3  # misses in a row after which a track is dropped
    min_separation: 16  # new tracks start at least this many pixels from existing ones
  hoofr:  # the HOOFR front end (the hoofr app): which matches it accepts
    max_distance: 64  # a match's Hamming distance at most (of 256)
    ratio: 0.8  # ratio test: a match's distance below ratio x the second best's (0.01 steps)
  frontend:  # the RGB-D front end (the frontend app): pose estimation and keyframes
    hypotheses: 100  # RANSAC samples (three matches each) per frame, at most
    ransac_confidence: 0.99  # ...fewer once a sample of three inliers has been drawn with this probability (at the best hypothesis' inlier share)
    inlier_pixels: 2  # reprojection error of an inlier, pixels
    min_inliers: 12  # fewer inliers: no pose (tracking lost)
    min_inlier_ratio: 0.5  # ...or fewer than this share of the matches with depth in both frames
    keyframe_translation_m: 0.1  # a new keyframe when the camera has moved this far from the last
    keyframe_rotation_deg: 5  # ...or turned this far
    keyframe_inlier_ratio: 0.5  # ...or fewer inliers than this share of the keyframe's points with depth
    keyframe_flow_cells: 1  # ...or when the next frame's predicted image motion from the keyframe (the inliers' mean, plus the last step) exceeds this many extractor cells (the matcher's reach is one cell); 0: no such rule
    drop_late_frames: true  # CPU extraction behind the camera: true takes the newest frame and skips the ones between; false takes every frame in order (latency grows; the run ends when the ring is overrun)
    frame_buffers: 8  # frame buffers of each VDMA's ring (grey and depth)
  slam:  # monocular EKF-SLAM with active search (the slam_ekf app): map, search and filter
    max_landmarks: 20  # the short-term map's landmarks at most
    max_updates: 6  # observations per EKF update at most (the most uncertain found first)
    search_sigma: 3  # search window: the bounding box of this many sigmas of the innovation; a match outside that ellipse is not taken
    max_window: 24  # the window's half-size cap, pixels
    max_distance: 20  # a match's Hamming distance at most (of 128)
    max_misses: 2  # failed searches in a row a landmark survives; one more deletes it
    min_separation: 20  # new landmarks start at FAST corners at least this many pixels from the others
    known_depth_m: 2  # the first frame's landmarks' depth, as a known target gives it (monocular scale is otherwise unobservable); later landmarks' prior too
    known_depth_sigma_m: 0.2  # ...its 1-sigma, metres
    inverse_depth_sigma: 0.5  # a later landmark's inverse-depth 1-sigma, 1/m (wide: depth is unknown)
    linearity_threshold: 0.1  # Civera's linearity index below which an inverse-depth landmark becomes a Euclidean point; 0: never
    acceleration_sigma: 4  # the constant-velocity model's linear acceleration 1-sigma, m/s^2
    angular_acceleration_sigma: 6  # ...angular, rad/s^2
    pixel_sigma: 1  # an observation's 1-sigma, pixels
    drop_late_frames: true  # behind the camera: true skips to the next frame the search can still take; false takes every frame in order and ends the run when it cannot
    frame_buffers: 8  # frame buffers of the VDMA's ring
  compute:  # the compute app's loop (the ISS benchmark)
    rounds: 5000000  # iterations of the hash-and-accumulate loop (about 9 instructions each)
run:  # how long to run, the seed and the trace
  frames: 0  # stop after this many frames are done; 0 = no frame limit
  sim_time: 100 ms  # stop at this simulated time; 0 s = no time limit
  seed: 1  # seed of every random choice in the run
  protocol_checks: true  # check TLM-2.0 base-protocol and AXI rules on every bus socket; a violation ends the run
  dump_features: false  # write features/frame_NNNNNN.csv: each feature list the firmware reports
  dump_tracks: false  # write tracks.csv (frame,track,x,y,distance): the tracks the firmware reports
  dump_matches: false  # write matches.csv (frame,query,best,best_distance,second_distance,accepted): the HOOFR matches the firmware reports
  dump_depth: false  # write depth/NNNNNN.png, the camera source's depth images (16-bit, 5000 per metre) when it has them (about 180 kB and 2.5 ms of zlib a VGA frame)
  trace:  # what trace.json records
    categories: [all]  # trace categories written to trace.json; [] traces nothing, [all] everything
    format: "json"  # json: trace.json as it is; json.gz: trace.json.gz, gzip-compressed on a host thread of its own (about 9x smaller, for long runs; Perfetto UI and slamvp-trace open it as it is)
    counter_window: 10 us  # window over which counter tracks (bandwidth, utilisation) are averaged
  vcd: []  # write waves.vcd (GTKWave) with the signals whose names match these globs: ["*"] for all, ["gic.*", "camera.*", "*.busy"]; the names are in vp/kernel/README.md
