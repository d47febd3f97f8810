run:
  frames: 2
---
run:
  frames: 3
