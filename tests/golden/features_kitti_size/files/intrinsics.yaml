# pinhole intrinsics (OpenCV convention: pixel centres at integer coordinates, no distortion)
width: 1241
height: 376
fx: 1074.737526096
fy: 1074.737526096
cx: 620.000000000
cy: 187.500000000
distortion: [0, 0, 0, 0, 0]
depth_scale: 5000
