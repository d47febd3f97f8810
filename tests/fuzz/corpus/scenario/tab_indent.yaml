run:
	frames: 1
