# pinhole intrinsics (OpenCV convention: pixel centres at integer coordinates, no distortion)
width: 640
height: 480
fx: 554.256258422
fy: 554.256258422
cx: 319.500000000
cy: 239.500000000
distortion: [0, 0, 0, 0, 0]
depth_scale: 5000
