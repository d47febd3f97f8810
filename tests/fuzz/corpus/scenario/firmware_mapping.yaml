camera: {width: 752, height: 480, timing: cvt_rb}
ips:
  fast_brief: {enabled: true, threshold: 20}
  correlator: {enabled: false}
platform: {vdma: {enabled: true}, dma: {enabled: true}}
software:
  firmware: track
  mapping: {extract: hw, correlate: hw}
  dump_symbols: [tracks]
