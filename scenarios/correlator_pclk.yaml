# The pixel clock each popcount implementation of the correlator sustains:
# the correlator's cores run on the pixel clock, one pixel per clock, so a
# variant's fmax is the highest pixel clock and fmax / (h_total x v_total) the
# highest VGA frame rate. metrics.json reports them for every variant under
# ips.correlator.variants (adder_tree 150.921 MHz, lut6 160.436 MHz, bram
# 140 MHz, from the paper's synthesis); this run uses lut6 at 150 MHz, the
# VGA timing at 357 fps. --set camera.pclk_hz=165MHz is refused (above lut6's
# fmax) unless ips.correlator.allow_overclock is set.
ips:
  correlator:
    enabled: true
    popcount: lut6
camera:
  pclk_hz: 150 MHz
run:
  frames: 0
  sim_time: 20 ms
  trace:
    categories: [camera, ip]
