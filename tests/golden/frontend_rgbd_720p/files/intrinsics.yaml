# pinhole intrinsics (OpenCV convention: pixel centres at integer coordinates, no distortion)
width: 1280
height: 720
fx: 1108.512516844
fy: 1108.512516844
cx: 639.500000000
cy: 359.500000000
distortion: [0, 0, 0, 0, 0]
depth_scale: 5000
